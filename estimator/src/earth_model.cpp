#include "gyrocompass/estimator/earth_model.hpp"

#include <GeographicLib/Constants.hpp>
#include <GeographicLib/NormalGravity.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace gyrocompass::estimator {
namespace {

constexpr double kMinLatitudeDeg = -90.0;
constexpr double kMaxLatitudeDeg = 90.0;
constexpr double kMinHeightM = -12000.0;
constexpr double kMaxHeightM = 20000.0;

// NaN fails both comparisons, so it is rejected too.
void require_in_range(const char* name, double value, double lo, double hi, const char* unit) {
  if (!(value >= lo && value <= hi)) {
    char text[160];
    std::snprintf(text, sizeof text, "EarthModel: %s = %.10g %s is outside [%g, %g] %s", name,
                  value, unit, lo, hi, unit);
    throw std::invalid_argument(text);
  }
}

}  // namespace

EarthModel::EarthModel(double latitude_deg, double height_m)
    : latitude_deg_(latitude_deg), height_m_(height_m) {
  require_in_range("latitude_deg", latitude_deg, kMinLatitudeDeg, kMaxLatitudeDeg, "deg");
  require_in_range("height_m", height_m, kMinHeightM, kMaxHeightM, "m");

  // gammay: northerly component, gammaz: upward component (negative) [m/s^2]; centrifugal
  // acceleration included. The return value is the normal potential, not needed here.
  double gammay = 0.0;
  double gammaz = 0.0;
  static_cast<void>(
      GeographicLib::NormalGravity::WGS84().Gravity(latitude_deg, height_m, gammay, gammaz));
  g_n_m_s2_ = Eigen::Vector3d(gammay, 0.0, -gammaz);  // NED: north, east, down

  const double lat_rad = latitude_deg * std::numbers::pi / 180.0;
  omega_ie_n_ = earth_rate_rad_s() * Eigen::Vector3d(std::cos(lat_rad), 0.0, -std::sin(lat_rad));

  const double a = GeographicLib::Constants::WGS84_a<double>();
  const double f = GeographicLib::Constants::WGS84_f<double>();
  const double e2 = f * (2.0 - f);
  const double s = std::sin(lat_rad);
  const double w = 1.0 - e2 * s * s;
  prime_radius_m_ = a / std::sqrt(w) + height_m;
  meridian_radius_m_ = a * (1.0 - e2) / (w * std::sqrt(w)) + height_m;
  // At a pole the east-west direction is undefined; tan(lat) is capped (transport rate about
  // the vertical there is meaningless anyway).
  tan_latitude_ = std::clamp(std::tan(lat_rad), -1e6, 1e6);
}

Eigen::Vector3d EarthModel::transport_rate_n_rad_s(const Eigen::Vector3d& v_n_m_s) const noexcept {
  return {v_n_m_s.y() / prime_radius_m_, -v_n_m_s.x() / meridian_radius_m_,
          -v_n_m_s.y() * tan_latitude_ / prime_radius_m_};
}

double EarthModel::earth_rate_rad_s() const noexcept {
  return GeographicLib::Constants::WGS84_omega<double>();
}

}  // namespace gyrocompass::estimator
