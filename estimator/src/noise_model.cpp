#include "gyrocompass/estimator/noise_model.hpp"

#include <cmath>
#include <numbers>

namespace gyrocompass::estimator {
namespace {

// Standard gravity g0 [m/s^2]: the definition of the unit "g" (and so of "mg") in datasheets,
// by CGPM 1901. It is a unit conversion factor, not the local gravity (see EarthModel).
constexpr double kStandardGravityM_S2 = 9.80665;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr double kSqrtSecondsPerHour = 60.0;  // sqrt(3600 s)

}  // namespace

NoiseModel NoiseModel::from_datasheet(double gyro_arw_deg_sqrt_h,
                                      double accel_noise_mg_sqrt_hz) noexcept {
  NoiseModel model;
  // deg/sqrt(h) -> rad/sqrt(s): 1 sqrt(h) = 60 sqrt(s).
  model.gyro_arw_rad_sqrt_s = gyro_arw_deg_sqrt_h * kRadPerDeg / kSqrtSecondsPerHour;
  // mg/sqrt(Hz) -> m/s^2/sqrt(Hz) = m/s/sqrt(s).
  model.accel_vrw_m_s_sqrt_s = accel_noise_mg_sqrt_hz * 1.0e-3 * kStandardGravityM_S2;
  return model;
}

}  // namespace gyrocompass::estimator
