#include "gyrocompass/estimator/alignment/static_aligner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "gyrocompass/common/range.hpp"
#include "gyrocompass/common/units.hpp"

namespace gyrocompass::estimator {
namespace {

using common::kNsPerS;
using common::kRadPerDeg;
// fault_reason is reserved to this size at construction so that add() never allocates;
// longer texts are truncated.
constexpr std::size_t kReasonCapacity = 255;
constexpr char kAxisName[3] = {'x', 'y', 'z'};
// 3600 s in blocks of 0.01 s (the component configuration's extremes): a ring of up to 46 MB.
constexpr std::size_t kMaxWindowBlocks = 360000;

void require(bool ok, const char* field, double value, const char* range) {
  common::require_in_range(ok, "AlignerConfig", field, value, range);
}

bool finite_nonnegative(double v) { return std::isfinite(v) && v >= 0.0; }

// printf into `out` without allocating: `out` has kReasonCapacity reserved (assign within the
// capacity does not reallocate); longer texts are truncated.
__attribute__((format(printf, 2, 3))) void set_reason(std::string& out, const char* format,
                                                      ...) noexcept {
  char text[kReasonCapacity + 1];
  va_list args;
  va_start(args, format);
  const int n = std::vsnprintf(text, sizeof text, format, args);
  va_end(args);
  const std::size_t len = n < 0 ? 0 : std::min(static_cast<std::size_t>(n), kReasonCapacity);
  out.assign(text, len);
}

}  // namespace

StaticAligner::StaticAligner(const AlignerConfig& config, const EarthModel& earth)
    : config_(config), earth_(earth) {
  const AlignerConfig& c = config_;
  require(c.window_s >= 1.0 && c.window_s <= 3600.0, "window_s", c.window_s, "[1, 3600] s");
  require(c.block_s >= 0.001 && c.block_s <= 60.0, "block_s", c.block_s, "[0.001, 60] s");
  require(c.block_s <= c.window_s, "block_s", c.block_s,
          "(0, window_s]: the window holds whole blocks");
  require(c.motion_k_sigma >= 3.0 && c.motion_k_sigma <= 100.0, "motion_k_sigma", c.motion_k_sigma,
          "[3, 100]");
  require(finite_nonnegative(c.motion_gyro_floor_rad_s), "motion_gyro_floor_rad_s",
          c.motion_gyro_floor_rad_s, "[0, inf) rad/s");
  require(finite_nonnegative(c.motion_accel_floor_m_s2), "motion_accel_floor_m_s2",
          c.motion_accel_floor_m_s2, "[0, inf) m/s^2");
  require(c.gravity_tolerance > 0.0 && c.gravity_tolerance <= 1.0, "gravity_tolerance",
          c.gravity_tolerance, "(0, 1]");
  require(finite_nonnegative(c.noise.gyro_arw_rad_sqrt_s), "noise.gyro_arw_rad_sqrt_s",
          c.noise.gyro_arw_rad_sqrt_s, "[0, inf) rad/sqrt(s)");
  require(finite_nonnegative(c.noise.accel_vrw_m_s_sqrt_s), "noise.accel_vrw_m_s_sqrt_s",
          c.noise.accel_vrw_m_s_sqrt_s, "[0, inf) m/s/sqrt(s)");
  for (int i = 0; i < 3; ++i) {
    require(std::isfinite(c.gyro_bias_rad_s[i]), "gyro_bias_rad_s[i]", c.gyro_bias_rad_s[i],
            "(-inf, inf) rad/s");
    require(std::isfinite(c.accel_bias_m_s2[i]), "accel_bias_m_s2[i]", c.accel_bias_m_s2[i],
            "(-inf, inf) m/s^2");
  }

  // 30 / 0.1 must give 300 blocks, not 301: allow for the rounding of the quotient.
  const double blocks = std::ceil(c.window_s / c.block_s - 1.0e-9);
  require(blocks <= static_cast<double>(kMaxWindowBlocks), "window_s / block_s", blocks,
          "[1, 360000] blocks (memory bound): use a longer block_s");
  blocks_ = BlockAccumulator(c.block_s);
  // The window slides by time (it spans window_s); the ring has room for twice the nominal
  // number of blocks because blocks may be shorter than block_s (gaps, bursty timestamps).
  ring_.assign(2 * static_cast<std::size_t>(std::max(blocks, 1.0)), WindowBlock{});
  solution_.fault_reason.reserve(kReasonCapacity);
  update_solution();
}

AlignmentState StaticAligner::add(const ImuMeasurement& m) noexcept {
  ++solution_.samples_total;
  if (!m.valid || !m.gyro_rad_s.allFinite() || !m.accel_m_s2.allFinite()) {
    ++solution_.invalid_samples;
    return solution_.state;
  }
  const std::int64_t t = m.t_ns;
  // Time running backwards (device reset, clock jump) closes what was collected so far as one
  // block; a sample block_s or more after the block's first belongs to the next block.
  const BlockAccumulator::Step step = blocks_.next(t);
  if (step.close_first) close_block();
  if (solution_.state == AlignmentState::kWaiting) {
    solution_.state = AlignmentState::kCollecting;
  }

  current_.gyro_sum += m.gyro_rad_s;
  current_.accel_sum += m.accel_m_s2;
  // Closed as soon as the block spans block_s, so that the answer does not wait for the next
  // sample (BlockAccumulator).
  if (blocks_.add(t, step)) close_block();
  return solution_.state;
}

void StaticAligner::restart() noexcept {
  clear_window();
  current_ = Block{};
  blocks_.drop_block();
  solution_.state = AlignmentState::kWaiting;
  solution_.fault_reason.clear();
  solution_.t_ns = 0;
  solution_.gyro_mean_rad_s.setZero();
  solution_.accel_mean_m_s2.setZero();
  update_solution();
}

void StaticAligner::set_earth(const EarthModel& earth) noexcept {
  earth_ = earth;
  update_solution();
}

void StaticAligner::close_block() noexcept {
  if (blocks_.count() == 0) {
    return;
  }
  const Block block = current_;
  current_ = Block{};
  const BlockAccumulator::Timing timing = blocks_.take();
  const double n = static_cast<double>(timing.count);
  const Eigen::Vector3d gyro_raw_mean = block.gyro_sum / n;
  const Eigen::Vector3d accel_raw_mean = block.accel_sum / n;
  const Eigen::Vector3d gyro_mean = gyro_raw_mean - config_.gyro_bias_rad_s;
  const Eigen::Vector3d accel_mean = accel_raw_mean - config_.accel_bias_m_s2;
  const double duration_s = n * timing.period_s;
  solution_.t_ns = timing.t_last_ns;

  // (a) gravity magnitude: catches unit errors (g instead of m/s^2), a wrong sensor, free fall.
  const double g = earth_.gravity_m_s2();
  const double accel_norm = accel_mean.norm();
  if (std::abs(accel_norm - g) > config_.gravity_tolerance * g) {
    clear_window();
    solution_.state = AlignmentState::kFault;
    set_reason(
        solution_.fault_reason,
        "accelerometer |mean| is %.6g m/s^2 but normal gravity here is %.6g m/s^2 "
        "(tolerance %.3g %%): check the accelerometer units (g vs m/s^2) and scale, or the IMU "
        "is accelerating",
        accel_norm, g, config_.gravity_tolerance * 100.0);
    solution_.gyro_mean_rad_s = gyro_mean;
    solution_.accel_mean_m_s2 = accel_mean;
    update_solution();
    return;
  }

  // (b) motion against the window (or against the earth rate when there is no window).
  if (block_is_motion(gyro_raw_mean, accel_raw_mean, duration_s)) {
    clear_window();
    if (solution_.state != AlignmentState::kMotionDetected) {
      ++solution_.motion_restarts;
    }
    solution_.state = AlignmentState::kMotionDetected;
    solution_.gyro_mean_rad_s = gyro_mean;
    solution_.accel_mean_m_s2 = accel_mean;
    update_solution();
    return;
  }

  // (c) still: the block joins the sliding window.
  WindowBlock entry;
  entry.gyro_integral = gyro_raw_mean * duration_s;
  entry.accel_integral = accel_raw_mean * duration_s;
  entry.count = timing.count;
  entry.duration_s = duration_s;
  push_block(entry);
  solution_.state = window_full_ ? AlignmentState::kAligned : AlignmentState::kCollecting;
  solution_.fault_reason.clear();
  update_solution();
}

bool StaticAligner::block_is_motion(const Eigen::Vector3d& gyro_mean,
                                    const Eigen::Vector3d& accel_mean, double duration_s) noexcept {
  const double k = config_.motion_k_sigma;
  const double arw = config_.noise.gyro_arw_rad_sqrt_s;
  const double vrw = config_.noise.accel_vrw_m_s_sqrt_s;

  if (ring_size_ == 0) {
    // No reference yet: a still gyro measures the earth rate, nothing more.
    const double rate = (gyro_mean - config_.gyro_bias_rad_s).norm();
    const double omega = earth_.earth_rate_rad_s();
    const double threshold =
        std::max(k * arw / std::sqrt(duration_s), config_.motion_gyro_floor_rad_s);
    if (std::abs(rate - omega) > threshold) {
      set_reason(
          solution_.fault_reason,
          "motion: gyro |mean| %.3e rad/s (%.4g deg/s) differs from the earth rate %.3e rad/s by "
          "%.3e rad/s (threshold %.3e rad/s)",
          rate, rate / kRadPerDeg, omega, std::abs(rate - omega), threshold);
      return true;
    }
    return false;
  }

  const double noise_scale = std::sqrt(1.0 / duration_s + 1.0 / window_.duration_s);
  const double gyro_threshold = std::max(k * arw * noise_scale, config_.motion_gyro_floor_rad_s);
  const double accel_threshold = std::max(k * vrw * noise_scale, config_.motion_accel_floor_m_s2);
  const Eigen::Vector3d gyro_step = gyro_mean - window_.gyro_integral / window_.duration_s;
  const Eigen::Vector3d accel_step = accel_mean - window_.accel_integral / window_.duration_s;

  // Report the axis that exceeds its threshold the most.
  double worst_ratio = 1.0;
  int worst_axis = -1;
  bool worst_is_gyro = true;
  for (int i = 0; i < 3; ++i) {
    const double gyro_ratio = std::abs(gyro_step[i]) / gyro_threshold;
    if (gyro_ratio > worst_ratio) {
      worst_ratio = gyro_ratio;
      worst_axis = i;
      worst_is_gyro = true;
    }
    const double accel_ratio = std::abs(accel_step[i]) / accel_threshold;
    if (accel_ratio > worst_ratio) {
      worst_ratio = accel_ratio;
      worst_axis = i;
      worst_is_gyro = false;
    }
  }
  if (worst_axis < 0) {
    return false;
  }
  const char axis = kAxisName[static_cast<std::size_t>(worst_axis)];
  if (worst_is_gyro) {
    set_reason(
        solution_.fault_reason,
        "motion: gyro %c block mean differs from the window mean by %.3e rad/s (%.4g deg/s), "
        "threshold %.3e rad/s",
        axis, gyro_step[worst_axis], gyro_step[worst_axis] / kRadPerDeg, gyro_threshold);
  } else {
    set_reason(solution_.fault_reason,
               "motion: accel %c block mean differs from the window mean by %.3e m/s^2, threshold "
               "%.3e m/s^2",
               axis, accel_step[worst_axis], accel_threshold);
  }
  return true;
}

void StaticAligner::push_block(const WindowBlock& block) noexcept {
  const std::size_t capacity = ring_.size();
  if (ring_size_ == capacity) {
    evict_oldest();
  }
  ring_[(ring_head_ + ring_size_) % capacity] = block;
  ++ring_size_;
  window_.gyro_integral += block.gyro_integral;
  window_.accel_integral += block.accel_integral;
  window_.count += block.count;
  window_.duration_s += block.duration_s;

  // Slide by time too, so that the window spans window_s also when blocks are longer than
  // block_s (samples further apart than block_s): drop the oldest blocks while the rest still
  // span window_s. Half a sample period of slack absorbs the rounding of the durations.
  const double slack_s = 0.5 * window_.duration_s / static_cast<double>(window_.count);
  while (ring_size_ > 1 &&
         window_.duration_s - ring_[ring_head_].duration_s + slack_s >= config_.window_s) {
    evict_oldest();
  }
  if (ring_size_ == capacity || window_.duration_s + slack_s >= config_.window_s) {
    window_full_ = true;
  }
}

void StaticAligner::evict_oldest() noexcept {
  if (ring_size_ == 0) {
    return;
  }
  const WindowBlock& oldest = ring_[ring_head_];
  window_.gyro_integral -= oldest.gyro_integral;
  window_.accel_integral -= oldest.accel_integral;
  window_.count -= oldest.count;
  window_.duration_s -= oldest.duration_s;
  ring_head_ = (ring_head_ + 1) % ring_.size();
  --ring_size_;
  // Adding and removing blocks for hours accumulates rounding in the sums; rebuild them from
  // the ring once per ring length (O(1) per block on average).
  if (++evictions_since_resum_ >= ring_.size()) {
    resum_window();
  }
}

void StaticAligner::resum_window() noexcept {
  evictions_since_resum_ = 0;
  window_ = WindowBlock{};
  for (std::size_t i = 0; i < ring_size_; ++i) {
    const WindowBlock& b = ring_[(ring_head_ + i) % ring_.size()];
    window_.gyro_integral += b.gyro_integral;
    window_.accel_integral += b.accel_integral;
    window_.count += b.count;
    window_.duration_s += b.duration_s;
  }
}

void StaticAligner::clear_window() noexcept {
  ring_head_ = 0;
  ring_size_ = 0;
  window_ = WindowBlock{};
  window_full_ = false;
  evictions_since_resum_ = 0;
}

void StaticAligner::update_solution() noexcept {
  AlignmentSolution& s = solution_;
  s.samples = window_.count;
  s.averaging_s = 0.0;
  s.attitude_valid = false;
  s.attitude = Attitude{};
  if (ring_size_ > 0 && window_.duration_s > 0.0) {
    // averaging_s = samples * mean sample period = the sum of the block durations.
    s.averaging_s = window_.duration_s;
    s.gyro_mean_rad_s = window_.gyro_integral / window_.duration_s - config_.gyro_bias_rad_s;
    s.accel_mean_m_s2 = window_.accel_integral / window_.duration_s - config_.accel_bias_m_s2;
    if (const auto attitude = triad_attitude(s.accel_mean_m_s2, s.gyro_mean_rad_s,
                                             earth_.gravity_n_m_s2(), earth_.omega_ie_n_rad_s())) {
      s.attitude = *attitude;
      s.attitude_valid = true;
    }
  }
  s.progress = std::min(1.0, s.averaging_s / config_.window_s);
  s.uncertainty =
      predict_uncertainty(config_.noise, s.averaging_s, earth_.latitude_deg() * kRadPerDeg,
                          earth_.gravity_m_s2(), earth_.earth_rate_rad_s());
}

}  // namespace gyrocompass::estimator
