#pragma once

#include <Eigen/Core>

namespace gyrocompass::estimator {

/// The two fields a static IMU measures, for a position on the WGS84 ellipsoid.
/// Gravity from GeographicLib::NormalGravity::WGS84() (centrifugal part included), earth rate
/// from GeographicLib::Constants::WGS84_omega(). Navigation frame: NED.
class EarthModel {
 public:
  /// @param latitude_deg geodetic latitude [deg], [-90, 90]
  /// @param height_m     height above the ellipsoid [m], [-12000, 20000]
  /// @throws std::invalid_argument naming the value and the allowed range.
  EarthModel(double latitude_deg, double height_m);

  [[nodiscard]] double latitude_deg() const noexcept { return latitude_deg_; }
  [[nodiscard]] double height_m() const noexcept { return height_m_; }
  /// Magnitude of normal gravity [m/s^2].
  [[nodiscard]] double gravity_m_s2() const noexcept { return g_n_m_s2_.norm(); }
  /// Earth rotation rate [rad/s].
  [[nodiscard]] double earth_rate_rad_s() const noexcept;
  /// Gravity vector in NED [m/s^2] (down component positive).
  [[nodiscard]] const Eigen::Vector3d& gravity_n_m_s2() const noexcept { return g_n_m_s2_; }
  /// Earth rate in NED [rad/s]: Omega_e * (cos(lat), 0, -sin(lat)).
  [[nodiscard]] const Eigen::Vector3d& omega_ie_n_rad_s() const noexcept { return omega_ie_n_; }
  /// WGS84 radii of curvature at this latitude plus the height [m]: meridian (north-south) and
  /// prime vertical (east-west).
  [[nodiscard]] double meridian_radius_m() const noexcept { return meridian_radius_m_; }
  [[nodiscard]] double prime_vertical_radius_m() const noexcept { return prime_radius_m_; }
  /// Transport rate of the NED frame for a NED velocity over the ellipsoid [rad/s]:
  /// (v_E / R_N, -v_N / R_M, -v_E tan(lat) / R_N).
  [[nodiscard]] Eigen::Vector3d transport_rate_n_rad_s(
      const Eigen::Vector3d& v_n_m_s) const noexcept;

 private:
  double latitude_deg_;
  double height_m_;
  Eigen::Vector3d g_n_m_s2_;
  Eigen::Vector3d omega_ie_n_;
  double meridian_radius_m_ = 0.0;
  double prime_radius_m_ = 0.0;
  double tan_latitude_ = 0.0;
};

}  // namespace gyrocompass::estimator
