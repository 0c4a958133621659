#pragma once

#include <Eigen/Core>

namespace gyrocompass::hal::sim {

/// The WGS84 earth (GeographicLib) at one point, in its local-level NED frame.
struct LocalEarth {
  double lat_rad = 0.0;              ///< geodetic latitude [rad]
  double height_m = 0.0;             ///< height above the ellipsoid [m]
  double meridian_radius_m = 0.0;    ///< M, radius of curvature in the meridian [m]
  double normal_radius_m = 0.0;      ///< N, radius of curvature in the prime vertical [m]
  Eigen::Vector3d omega_ie_n_rad_s;  ///< earth rate Omega (cos lat, 0, -sin lat) [rad/s]
  Eigen::Vector3d g_n_m_s2;          ///< normal gravity (down positive) [m/s^2]

  /// Transport rate of the local-level frame for the NED ground velocity v_n [rad/s]:
  /// (v_E / (N + h), -v_N / (M + h), -v_E tan(lat) / (N + h)).
  [[nodiscard]] Eigen::Vector3d transport_rate_n_rad_s(const Eigen::Vector3d& v_n_m_s) const;
};

/// The earth at geodetic lat_deg, height_m.
[[nodiscard]] LocalEarth local_earth(double lat_deg, double height_m);

/// The earth at a point `position_n_m` (north, east, down [m]) from an origin at
/// origin_lat_deg / origin_height_m: latitude origin + north / (M0 + h0), height h0 - down.
/// (The north distance is converted with the radius at the origin: over 10 km this puts the
/// latitude off by < 1e-8 rad, a gravity change < 1e-9 m/s^2. Longitude is not needed: nothing
/// of the normal field depends on it.)
[[nodiscard]] LocalEarth local_earth_at(double origin_lat_deg, double origin_height_m,
                                        const Eigen::Vector3d& position_n_m);

}  // namespace gyrocompass::hal::sim
