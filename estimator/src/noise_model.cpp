#include "gyrocompass/estimator/noise_model.hpp"

#include <cmath>
#include <numbers>

#include "gyrocompass/common/units.hpp"

namespace gyrocompass::estimator {
namespace {

// Standard gravity g0: the definition of the unit "g" (and so of "mg") in datasheets, a unit
// conversion factor, not the local gravity (see EarthModel).
using common::kRadPerDeg;
using common::kStandardGravity_m_s2;
constexpr double kSqrtSecondsPerHour = 60.0;  // sqrt(3600 s)

}  // namespace

NoiseModel NoiseModel::from_datasheet(double gyro_arw_deg_sqrt_h,
                                      double accel_noise_mg_sqrt_hz) noexcept {
  NoiseModel model;
  // deg/sqrt(h) -> rad/sqrt(s): 1 sqrt(h) = 60 sqrt(s).
  model.gyro_arw_rad_sqrt_s = gyro_arw_deg_sqrt_h * kRadPerDeg / kSqrtSecondsPerHour;
  // mg/sqrt(Hz) -> m/s^2/sqrt(Hz) = m/s/sqrt(s).
  model.accel_vrw_m_s_sqrt_s = accel_noise_mg_sqrt_hz * 1.0e-3 * kStandardGravity_m_s2;
  return model;
}

}  // namespace gyrocompass::estimator
