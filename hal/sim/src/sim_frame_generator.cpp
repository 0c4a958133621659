#include "gyrocompass/hal/sim/sim_frame_generator.hpp"

#include <cmath>
#include <numbers>

#include "gyrocompass/hal/imu_sample.hpp"
#include "gyrocompass/hal/sim/sim_truth.hpp"
#include "gyrocompass/hal/standard_gravity.hpp"

namespace gyrocompass::hal::sim {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr double kSqrtSecondsPerHour = 60.0;  // sqrt(3600 s/h)
constexpr double kG0PerMilliG = 1e-3 * kStandardGravity_m_s2;
constexpr std::uint64_t kSequenceModulus = 128;

}  // namespace

SimFrameGenerator::SimFrameGenerator(const SimConfig& config) : config_(config) {
  validate(config_);
  const SimTruth truth = sim_truth(config_);
  const double rate_hz = config_.rate_hz;
  // Output units: a delta angle is the mean rate over the frame times the frame period.
  const double gyro_scale = config_.rotation == RotationFormat::kDelta ? 1.0 / rate_hz : 1.0;
  const double arw_rad_sqrt_s = config_.arw_deg_sqrt_h * kRadPerDeg / kSqrtSecondsPerHour;
  const double accel_density_m_s2_sqrt_hz = config_.accel_noise_mg_sqrt_hz * kG0PerMilliG;
  gyro_sigma_ = arw_rad_sqrt_s * std::sqrt(rate_hz) * gyro_scale;
  accel_sigma_g_ = accel_density_m_s2_sqrt_hz * std::sqrt(rate_hz) / kStandardGravity_m_s2;
  for (int axis = 0; axis < 3; ++axis) {
    const auto i = static_cast<std::size_t>(axis);
    gyro_mean_[i] = (truth.gyro_rad_s[axis] + truth.gyro_bias_rad_s[axis]) * gyro_scale;
    accel_mean_g_[i] =
        (truth.accel_m_s2[axis] + truth.accel_bias_m_s2[axis]) / kStandardGravity_m_s2;
  }
  temperature_ = static_cast<std::int16_t>(std::lround(config_.temperature_c));
  frame_limit_ = sim::frame_limit(config_);
  rng_.seed(config_.seed);
}

KvhFrame SimFrameGenerator::next() noexcept {
  KvhFrame frame;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    double gyro = gyro_mean_[axis];
    if (gyro_sigma_ > 0.0) gyro += gyro_sigma_ * normal_(rng_);
    frame.gyro[axis] = static_cast<float>(gyro);
  }
  for (std::size_t axis = 0; axis < 3; ++axis) {
    double accel = accel_mean_g_[axis];
    if (accel_sigma_g_ > 0.0) accel += accel_sigma_g_ * normal_(rng_);
    frame.accel_g[axis] = static_cast<float>(accel);
  }
  frame.status = kStatusAllValid;
  frame.sequence = static_cast<std::uint8_t>(frames_ % kSequenceModulus);
  frame.temperature = temperature_;
  ++frames_;
  return frame;
}

}  // namespace gyrocompass::hal::sim
