#include "gyrocompass/estimator/alignment/heading_uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gyrocompass::estimator {
namespace {

// An angle error with a sigma of pi (heading) or pi/2 (tilt, the range of pitch) carries no
// information; larger values are reported at the cap.
constexpr double kMaxHeadingStdRad = std::numbers::pi;
constexpr double kMaxTiltStdRad = std::numbers::pi / 2.0;

double cap(double value, double max_value) noexcept {
  return std::isfinite(value) && value >= 0.0 ? std::min(value, max_value) : max_value;
}

}  // namespace

AttitudeUncertainty predict_uncertainty(const NoiseModel& noise, double averaging_s,
                                        double latitude_rad, double gravity_m_s2,
                                        double earth_rate_rad_s) noexcept {
  AttitudeUncertainty u;
  u.roll_std_rad = kMaxTiltStdRad;
  u.pitch_std_rad = kMaxTiltStdRad;
  u.heading_std_rad = kMaxHeadingStdRad;
  const bool usable = averaging_s > 0.0 && gravity_m_s2 > 0.0 && earth_rate_rad_s > 0.0 &&
                      std::isfinite(latitude_rad) && std::isfinite(averaging_s);
  if (usable) {
    const double sqrt_t = std::sqrt(averaging_s);
    // Mean of white noise over T: sigma = density / sqrt(T), per axis.
    const double tilt_std = noise.accel_vrw_m_s_sqrt_s / (sqrt_t * gravity_m_s2);
    const double horizontal_rate = earth_rate_rad_s * std::cos(latitude_rad);
    const double gyro_term = noise.gyro_arw_rad_sqrt_s / (sqrt_t * horizontal_rate);
    const double level_term = tilt_std * std::tan(latitude_rad);
    u.roll_std_rad = cap(tilt_std, kMaxTiltStdRad);
    u.pitch_std_rad = u.roll_std_rad;
    u.heading_std_rad = cap(std::hypot(gyro_term, level_term), kMaxHeadingStdRad);
  }
  // Diagonal: the heading error does correlate with the tilt about north (the tan(lat) term),
  // but how that tilt splits into roll and pitch depends on the heading, which this model does
  // not take. The correlation coefficient is level_term / heading_std (about 2e-3 for a
  // KVH 1750 at 49 deg), so it is left out.
  u.covariance_rpy_rad2.setZero();
  u.covariance_rpy_rad2(0, 0) = u.roll_std_rad * u.roll_std_rad;
  u.covariance_rpy_rad2(1, 1) = u.pitch_std_rad * u.pitch_std_rad;
  u.covariance_rpy_rad2(2, 2) = u.heading_std_rad * u.heading_std_rad;
  return u;
}

}  // namespace gyrocompass::estimator
