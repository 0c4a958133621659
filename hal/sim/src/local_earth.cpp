#include "gyrocompass/hal/sim/local_earth.hpp"

#include <GeographicLib/Constants.hpp>
#include <GeographicLib/NormalGravity.hpp>
#include <cmath>
#include <numbers>

#include "gyrocompass/common/units.hpp"

namespace gyrocompass::hal::sim {
namespace {

using common::kRadPerDeg;

void radii(double lat_rad, double& meridian_m, double& normal_m) {
  const double a = GeographicLib::Constants::WGS84_a<double>();
  const double f = GeographicLib::Constants::WGS84_f<double>();
  const double e2 = f * (2.0 - f);
  const double s = std::sin(lat_rad);
  const double w2 = 1.0 - e2 * s * s;
  normal_m = a / std::sqrt(w2);
  meridian_m = a * (1.0 - e2) / (w2 * std::sqrt(w2));
}

}  // namespace

Eigen::Vector3d LocalEarth::transport_rate_n_rad_s(const Eigen::Vector3d& v_n_m_s) const {
  const double rn = normal_radius_m + height_m;
  const double rm = meridian_radius_m + height_m;
  return {v_n_m_s.y() / rn, -v_n_m_s.x() / rm, -v_n_m_s.y() * std::tan(lat_rad) / rn};
}

LocalEarth local_earth(double lat_deg, double height_m) {
  LocalEarth e;
  e.lat_rad = lat_deg * kRadPerDeg;
  e.height_m = height_m;
  radii(e.lat_rad, e.meridian_radius_m, e.normal_radius_m);
  e.omega_ie_n_rad_s = GeographicLib::Constants::WGS84_omega<double>() *
                       Eigen::Vector3d(std::cos(e.lat_rad), 0.0, -std::sin(e.lat_rad));
  double gamma_north = 0.0;
  double gamma_up = 0.0;
  (void)GeographicLib::NormalGravity::WGS84().Gravity(lat_deg, height_m, gamma_north, gamma_up);
  e.g_n_m_s2 = Eigen::Vector3d(gamma_north, 0.0, -gamma_up);
  return e;
}

LocalEarth local_earth_at(double origin_lat_deg, double origin_height_m,
                          const Eigen::Vector3d& position_n_m) {
  double meridian_m = 0.0;
  double normal_m = 0.0;
  radii(origin_lat_deg * kRadPerDeg, meridian_m, normal_m);
  const double lat_deg =
      origin_lat_deg + position_n_m.x() / (meridian_m + origin_height_m) / kRadPerDeg;
  return local_earth(lat_deg, origin_height_m - position_n_m.z());
}

}  // namespace gyrocompass::hal::sim
