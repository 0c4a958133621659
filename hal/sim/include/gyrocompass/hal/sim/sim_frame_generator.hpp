#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "gyrocompass/hal/kvh_format_a.hpp"
#include "gyrocompass/hal/sim/increment_generator.hpp"
#include "gyrocompass/hal/sim/pose_schedule.hpp"
#include "gyrocompass/hal/sim/sim_config.hpp"

namespace gyrocompass::hal::sim {

/// Produces the Format A frames of a SimConfig: per frame, truth + bias + white noise
/// (rate std ARW * sqrt(rate_hz), accel std density * sqrt(rate_hz)), gyro as delta angle
/// (rate / rate_hz) or rate, accel in g, all axes valid, sequence 0..127 wrapping.
/// Per-frame constants are precomputed; next() only draws six normals (none if noise is off).
/// Multi-pose configs (SimConfig::poses) follow a PoseSchedule: holds use precomputed means per
/// pose; during a transition each frame evaluates the attitude and body rate at the middle of
/// its sample period (gyro = R_nb^T omega_ie_n + omega_nb_b, accel = -R_nb^T g_n).
/// Moving-base, quantised or coloured-noise configs (uses_increments()) take each frame from an
/// IncrementGenerator (errors from imu_error_model()): gyro = dtheta (delta) or dtheta * rate_hz
/// (rate), accel = dv * rate_hz in g.
class SimFrameGenerator {
 public:
  /// Throws SourceError if `config` is invalid (see validate()).
  explicit SimFrameGenerator(const SimConfig& config);

  /// True when the configured duration has been emitted (never for duration 0).
  [[nodiscard]] bool finished() const noexcept {
    return frame_limit_ != 0 && frames_ >= frame_limit_;
  }
  /// The next frame; keeps producing past finished() if asked.
  [[nodiscard]] KvhFrame next() noexcept;

  /// Frames produced so far.
  [[nodiscard]] std::uint64_t frames() const noexcept { return frames_; }
  /// round(duration_s * rate_hz); 0 = unlimited.
  [[nodiscard]] std::uint64_t frame_limit() const noexcept { return frame_limit_; }
  /// The validated configuration.
  [[nodiscard]] const SimConfig& config() const noexcept { return config_; }

 private:
  /// Means in output units for frame `index` (multi-pose configs).
  void schedule_means(std::uint64_t index, std::array<double, 3>& gyro,
                      std::array<double, 3>& accel_g) noexcept;

  SimConfig config_;
  std::optional<IncrementGenerator> increments_;  // moving base only
  std::array<double, 3> gyro_mean_{};             // output units (rad per frame or rad/s)
  std::array<double, 3> accel_mean_g_{};
  // Multi-pose: the schedule, the error-free earth rate and gravity in NED, the constant
  // error terms (biases) and per-pose hold means, all in output units.
  PoseSchedule schedule_;
  bool multi_pose_ = false;
  std::size_t segment_hint_ = 0;
  Eigen::Vector3d omega_ie_n_rad_s_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d g_n_m_s2_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_rad_s_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_m_s2_ = Eigen::Vector3d::Zero();
  double gyro_scale_ = 1.0;  // rad/s -> output units
  std::vector<std::array<double, 3>> pose_gyro_mean_;
  std::vector<std::array<double, 3>> pose_accel_mean_g_;
  double gyro_sigma_ = 0.0;  // output units
  double accel_sigma_g_ = 0.0;
  std::int16_t temperature_ = 0;
  std::uint64_t frame_limit_ = 0;
  std::uint64_t frames_ = 0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace gyrocompass::hal::sim
