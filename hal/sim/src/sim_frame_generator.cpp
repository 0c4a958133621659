#include "gyrocompass/hal/sim/sim_frame_generator.hpp"

#include <cmath>
#include <numbers>

#include "gyrocompass/common/units.hpp"
#include "gyrocompass/hal/imu_sample.hpp"
#include "gyrocompass/hal/sim/sim_truth.hpp"
#include "gyrocompass/hal/standard_gravity.hpp"

namespace gyrocompass::hal::sim {
namespace {

using common::kRadPerDeg;
constexpr double kSqrtSecondsPerHour = 60.0;  // sqrt(3600 s/h)
constexpr double kG0PerMilliG = 1e-3 * kStandardGravity_m_s2;
constexpr std::uint64_t kSequenceModulus = 128;

}  // namespace

SimFrameGenerator::SimFrameGenerator(const SimConfig& config) : config_(config), schedule_(config) {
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
  if (!config_.poses.empty()) {
    multi_pose_ = true;
    omega_ie_n_rad_s_ = truth.omega_ie_n;
    g_n_m_s2_ = truth.g_n;
    gyro_bias_rad_s_ = truth.gyro_bias_rad_s;
    accel_bias_m_s2_ = truth.accel_bias_m_s2;
    gyro_scale_ = gyro_scale;
    for (std::size_t p = 0; p < schedule_.pose_count(); ++p) {
      const Eigen::Matrix3d& R_nb = schedule_.pose_attitude(p);
      const Eigen::Vector3d gyro = R_nb.transpose() * omega_ie_n_rad_s_ + gyro_bias_rad_s_;
      const Eigen::Vector3d accel = -(R_nb.transpose() * g_n_m_s2_) + accel_bias_m_s2_;
      std::array<double, 3> g{};
      std::array<double, 3> a{};
      for (int axis = 0; axis < 3; ++axis) {
        g[static_cast<std::size_t>(axis)] = gyro[axis] * gyro_scale;
        a[static_cast<std::size_t>(axis)] = accel[axis] / kStandardGravity_m_s2;
      }
      pose_gyro_mean_.push_back(g);
      pose_accel_mean_g_.push_back(a);
    }
  }
  temperature_ = static_cast<std::int16_t>(std::lround(config_.temperature_c));
  frame_limit_ = sim::frame_limit(config_);
  rng_.seed(config_.seed);
  if (uses_increments(config_)) {
    increments_.emplace(effective_trajectory(config_), config_.lat_deg, config_.height_m, rate_hz,
                        imu_error_model(config_));
  }
}

void SimFrameGenerator::schedule_means(std::uint64_t index, std::array<double, 3>& gyro,
                                       std::array<double, 3>& accel_g) noexcept {
  // Middle of the sample period: a delta angle is the rate integrated over it.
  const double t_s = (static_cast<double>(index) + 0.5) / config_.rate_hz;
  const PoseSchedule::State state = schedule_.at(t_s, segment_hint_);
  if (!state.moving) {
    gyro = pose_gyro_mean_[state.pose];
    accel_g = pose_accel_mean_g_[state.pose];
    return;
  }
  const Eigen::Vector3d w =
      state.R_nb.transpose() * omega_ie_n_rad_s_ + state.omega_nb_b_rad_s + gyro_bias_rad_s_;
  const Eigen::Vector3d f = -(state.R_nb.transpose() * g_n_m_s2_) + accel_bias_m_s2_;
  for (int axis = 0; axis < 3; ++axis) {
    gyro[static_cast<std::size_t>(axis)] = w[axis] * gyro_scale_;
    accel_g[static_cast<std::size_t>(axis)] = f[axis] / kStandardGravity_m_s2;
  }
}

KvhFrame SimFrameGenerator::next() noexcept {
  KvhFrame frame;
  if (increments_) {
    const ImuIncrement inc = increments_->next();
    const double gyro_scale = config_.rotation == RotationFormat::kDelta ? 1.0 : config_.rate_hz;
    for (int axis = 0; axis < 3; ++axis) {
      const auto i = static_cast<std::size_t>(axis);
      frame.gyro[i] = static_cast<float>(inc.dtheta_rad[axis] * gyro_scale);
      frame.accel_g[i] =
          static_cast<float>(inc.dv_m_s[axis] * config_.rate_hz / kStandardGravity_m_s2);
    }
    frame.status = kStatusAllValid;
    frame.sequence = static_cast<std::uint8_t>(frames_ % kSequenceModulus);
    frame.temperature = temperature_;
    ++frames_;
    return frame;
  }
  if (multi_pose_) schedule_means(frames_, gyro_mean_, accel_mean_g_);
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
