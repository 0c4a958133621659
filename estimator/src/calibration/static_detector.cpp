#include "gyrocompass/estimator/calibration/static_detector.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "gyrocompass/common/range.hpp"
#include "gyrocompass/common/text.hpp"
#include "gyrocompass/common/units.hpp"

namespace gyrocompass::estimator {
namespace {

using common::kDegPerRad;
using common::kNsPerS;
constexpr std::uint64_t kMinBlockSamples = 4;  // fewer: no meaningful variance
constexpr char kAxisName[3] = {'x', 'y', 'z'};
constexpr std::size_t kListedIntervals = 4;

void require(bool ok, const char* field, double value, const char* range) {
  common::require_in_range(ok, "StaticDetectorConfig", field, value, range);
}

using common::format;

double median(std::vector<float> values) {
  if (values.empty()) return 0.0;
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return static_cast<double>(*mid);
}

int argmax(const Eigen::Vector3d& v) {
  int best = 0;
  for (int i = 1; i < 3; ++i) {
    if (v[i] > v[best]) best = i;
  }
  return best;
}

}  // namespace

const char* to_string(IntervalKind kind) noexcept {
  switch (kind) {
    case IntervalKind::kPose:
      return "pose";
    case IntervalKind::kTooShort:
      return "too_short";
    case IntervalKind::kMotion:
      return "motion";
    case IntervalKind::kGap:
      return "gap";
  }
  return "unknown";
}

StaticDetector::StaticDetector(const StaticDetectorConfig& config, const EarthModel& earth)
    : config_(config), earth_(earth) {
  const StaticDetectorConfig& c = config_;
  require(c.block_s >= 0.01 && c.block_s <= 10.0, "block_s", c.block_s, "[0.01, 10] s");
  require(c.min_pose_s >= 1.0 && c.min_pose_s <= 1e5, "min_pose_s", c.min_pose_s, "[1, 1e5] s");
  require(c.trim_s >= 0.0 && c.trim_s <= 60.0, "trim_s", c.trim_s, "[0, 60] s");
  require(c.variance_factor >= 1.2 && c.variance_factor <= 1e4, "variance_factor",
          c.variance_factor, "[1.2, 1e4]");
  require(c.mean_k_sigma >= 3.0 && c.mean_k_sigma <= 100.0, "mean_k_sigma", c.mean_k_sigma,
          "[3, 100]");
  require(c.step_gyro_floor_rad_s >= 0.0 && std::isfinite(c.step_gyro_floor_rad_s),
          "step_gyro_floor_rad_s", c.step_gyro_floor_rad_s, "[0, inf) rad/s");
  require(c.step_accel_floor_m_s2 >= 0.0 && std::isfinite(c.step_accel_floor_m_s2),
          "step_accel_floor_m_s2", c.step_accel_floor_m_s2, "[0, inf) m/s^2");
  require(c.max_gyro_bias_rad_s >= 0.0 && c.max_gyro_bias_rad_s <= 0.1, "max_gyro_bias_rad_s",
          c.max_gyro_bias_rad_s, "[0, 0.1] rad/s");
  require(c.gravity_tolerance > 0.0 && c.gravity_tolerance <= 1.0, "gravity_tolerance",
          c.gravity_tolerance, "(0, 1]");
  require(c.noise.gyro_arw_rad_sqrt_s > 0.0 && std::isfinite(c.noise.gyro_arw_rad_sqrt_s),
          "noise.gyro_arw_rad_sqrt_s", c.noise.gyro_arw_rad_sqrt_s, "(0, inf) rad/sqrt(s)");
  require(c.noise.accel_vrw_m_s_sqrt_s > 0.0 && std::isfinite(c.noise.accel_vrw_m_s_sqrt_s),
          "noise.accel_vrw_m_s_sqrt_s", c.noise.accel_vrw_m_s_sqrt_s, "(0, inf) m/s/sqrt(s)");
  blocks_ = BlockAccumulator(c.block_s);
  trim_blocks_ = static_cast<std::size_t>(std::ceil(c.trim_s / c.block_s - 1e-9));
}

void StaticDetector::add(const ImuMeasurement& m) noexcept {
  ++samples_;
  if (!m.valid || !m.gyro_rad_s.allFinite() || !m.accel_m_s2.allFinite()) {
    ++invalid_samples_;
    return;
  }
  const std::int64_t t = m.t_ns;
  const BlockAccumulator::Step step = blocks_.next(t);
  if (step.backwards) {
    close_block();
    end_run();
  } else if (step.gap) {
    // A hole in the stream: what came before cannot be joined with what follows.
    close_block();
    end_run();
    DetectorInterval gap;
    gap.kind = IntervalKind::kGap;
    gap.t_start_s = static_cast<double>(t - step.interval_ns) / kNsPerS;
    gap.t_end_s = static_cast<double>(t) / kNsPerS;
    gap.reason = format("no samples for %.3f s", static_cast<double>(step.interval_ns) / kNsPerS);
    if (in_motion_) {
      intervals_.push_back(
          {IntervalKind::kMotion, motion_start_s_, motion_end_s_, 0, motion_reason_});
      in_motion_ = false;
    }
    intervals_.push_back(gap);
  } else if (step.close_first) {
    close_block();
  }
  if (blocks_.count() == 0) {
    acc_ = Accumulator{};
    acc_.gyro_ref = m.gyro_rad_s;
    acc_.accel_ref = m.accel_m_s2;
  }
  const Eigen::Vector3d dg = m.gyro_rad_s - acc_.gyro_ref;
  const Eigen::Vector3d da = m.accel_m_s2 - acc_.accel_ref;
  acc_.gyro_sum += dg;
  acc_.accel_sum += da;
  acc_.gyro_sq += dg.cwiseAbs2();
  acc_.accel_sq += da.cwiseAbs2();
  if (blocks_.add(t, step)) close_block();
}

void StaticDetector::finish() noexcept {
  close_block();
  end_run();
  if (in_motion_) {
    intervals_.push_back(
        {IntervalKind::kMotion, motion_start_s_, motion_end_s_, 0, motion_reason_});
    in_motion_ = false;
  }
}

void StaticDetector::note_motion(double t_start_s, double t_end_s, const std::string& reason,
                                 double severity) {
  if (!in_motion_) {
    in_motion_ = true;
    motion_start_s_ = t_start_s;
    motion_worst_ratio_ = 0.0;
    motion_reason_.clear();
  }
  motion_end_s_ = t_end_s;
  // The interval keeps the reason of its most severe block.
  if (severity > motion_worst_ratio_) {
    motion_worst_ratio_ = severity;
    motion_reason_ = reason;
  }
}

void StaticDetector::close_block() noexcept {
  if (blocks_.count() == 0) return;
  const Accumulator acc = acc_;
  acc_ = Accumulator{};
  const BlockAccumulator::Timing timing = blocks_.take();
  const double n = static_cast<double>(timing.count);
  const double period = timing.period_s;
  Block block;
  block.count = timing.count;
  block.t_first_ns = timing.t_first_ns;
  block.t_last_ns = timing.t_last_ns;
  block.duration_s = n * period;
  block.gyro_mean = acc.gyro_ref + acc.gyro_sum / n;
  block.accel_mean = acc.accel_ref + acc.accel_sum / n;
  const double t_start_s = static_cast<double>(timing.t_first_ns) / kNsPerS;
  const double t_end_s = static_cast<double>(timing.t_last_ns) / kNsPerS + period;

  const double arw = config_.noise.gyro_arw_rad_sqrt_s;
  const double vrw = config_.noise.accel_vrw_m_s_sqrt_s;
  const double k = config_.mean_k_sigma;
  const double g = earth_.gravity_m_s2();
  const double omega = earth_.earth_rate_rad_s();

  // Each verdict as a severity (statistic / threshold; > 1 fails) and a reason.
  double severity = 0.0;
  std::string reason;
  const auto consider = [&](double s, const std::string& why) {
    if (s > severity) {
      severity = s;
      reason = why;
    }
  };
  bool ratios_valid = false;
  double gyro_ratio = 0.0;
  double accel_ratio = 0.0;
  if (timing.count < kMinBlockSamples) {
    consider(2.0,
             format("blocks of %.0f samples are too few for a variance test (raise block_s)", n));
  } else {
    const Eigen::Vector3d gyro_var =
        ((acc.gyro_sq - acc.gyro_sum.cwiseAbs2() / n) / (n - 1.0)).cwiseMax(0.0);
    const Eigen::Vector3d accel_var =
        ((acc.accel_sq - acc.accel_sum.cwiseAbs2() / n) / (n - 1.0)).cwiseMax(0.0);
    const double rate_hz = 1.0 / period;
    const double gyro_model = arw * arw * rate_hz;
    const double accel_model = vrw * vrw * rate_hz;
    const int gi = argmax(gyro_var);
    const int ai = argmax(accel_var);
    gyro_ratio = gyro_var[gi] / gyro_model;
    accel_ratio = accel_var[ai] / accel_model;
    const double factor = config_.variance_factor;
    consider(gyro_ratio / factor,
             format("gyro %c variance %.3g x the noise model (limit %.3g x)",
                    kAxisName[static_cast<std::size_t>(gi)], gyro_ratio, factor));
    consider(accel_ratio / factor,
             format("accel %c variance %.3g x the noise model (limit %.3g x)",
                    kAxisName[static_cast<std::size_t>(ai)], accel_ratio, factor));
    ratios_valid = true;
  }
  const double rate_excess = std::abs(block.gyro_mean.norm() - omega);
  const double turn_limit =
      config_.max_gyro_bias_rad_s + k * arw / std::sqrt(std::max(block.duration_s, 1e-9));
  consider(rate_excess / turn_limit,
           format("turning: |mean gyro| differs from the earth rate by %.3g deg/s (limit %.3g "
                  "deg/s)",
                  rate_excess * kDegPerRad, turn_limit * kDegPerRad));
  const double gravity_excess = std::abs(block.accel_mean.norm() - g);
  const double gravity_limit = config_.gravity_tolerance * g;
  consider(gravity_excess / gravity_limit,
           format("|mean accel| %.5g m/s^2 but gravity is %.5g m/s^2 (tolerance %.3g %%)",
                  block.accel_mean.norm(), g, 100.0 * config_.gravity_tolerance));

  if (ratios_valid && rate_excess <= turn_limit && gravity_excess <= gravity_limit) {
    gyro_ratios_.push_back(static_cast<float>(gyro_ratio));
    accel_ratios_.push_back(static_cast<float>(accel_ratio));
  }
  if (severity > 1.0) {
    end_run();
    note_motion(t_start_s, t_end_s, reason, severity);
    return;
  }

  // Still. A step against the run mean ends the run (a new pose starts).
  if (!run_.empty()) {
    const double scale = std::sqrt(1.0 / block.duration_s + 1.0 / run_duration_s_);
    const double gyro_limit = std::max(k * arw * scale, config_.step_gyro_floor_rad_s);
    const double accel_limit = std::max(k * vrw * scale, config_.step_accel_floor_m_s2);
    const Eigen::Vector3d gyro_step = block.gyro_mean - run_gyro_sum_ / run_duration_s_;
    const Eigen::Vector3d accel_step = block.accel_mean - run_accel_sum_ / run_duration_s_;
    if (gyro_step.cwiseAbs().maxCoeff() > gyro_limit ||
        accel_step.cwiseAbs().maxCoeff() > accel_limit) {
      end_run();
    }
  }
  if (in_motion_) {
    intervals_.push_back(
        {IntervalKind::kMotion, motion_start_s_, motion_end_s_, 0, motion_reason_});
    in_motion_ = false;
  }
  run_.push_back(block);
  run_gyro_sum_ += block.gyro_mean * block.duration_s;
  run_accel_sum_ += block.accel_mean * block.duration_s;
  run_duration_s_ += block.duration_s;
}

void StaticDetector::end_run() noexcept {
  if (run_.empty()) return;
  const std::vector<Block> blocks = std::move(run_);
  run_.clear();
  run_gyro_sum_.setZero();
  run_accel_sum_.setZero();
  run_duration_s_ = 0.0;

  const Block& first = blocks.front();
  const Block& last = blocks.back();
  const double last_period = last.duration_s / static_cast<double>(last.count);
  const double t_start_s = static_cast<double>(first.t_first_ns) / kNsPerS;
  const double t_end_s = static_cast<double>(last.t_last_ns) / kNsPerS + last_period;
  const std::size_t trim = trim_blocks_;
  double kept_s = 0.0;
  if (blocks.size() > 2 * trim) {
    for (std::size_t i = trim; i < blocks.size() - trim; ++i) kept_s += blocks[i].duration_s;
  }
  if (!(kept_s >= config_.min_pose_s)) {
    DetectorInterval rejected;
    rejected.kind = IntervalKind::kTooShort;
    rejected.t_start_s = t_start_s;
    rejected.t_end_s = t_end_s;
    rejected.reason = format(
        "still for %.1f s, %.1f s after trimming %.1f s at each end: shorter than the %.1f s "
        "minimum pose",
        t_end_s - t_start_s, kept_s, static_cast<double>(trim) * config_.block_s,
        config_.min_pose_s);
    intervals_.push_back(rejected);
    return;
  }

  StaticPose pose;
  Eigen::Vector3d gyro_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_sum = Eigen::Vector3d::Zero();
  const std::size_t begin = trim;
  const std::size_t end = blocks.size() - trim;
  for (std::size_t i = begin; i < end; ++i) {
    const Block& b = blocks[i];
    const double count = static_cast<double>(b.count);
    gyro_sum += b.gyro_mean * count;
    accel_sum += b.accel_mean * count;
    pose.samples += b.count;
    pose.duration_s += b.duration_s;
  }
  const double samples = static_cast<double>(pose.samples);
  pose.gyro_mean_rad_s = gyro_sum / samples;
  pose.accel_mean_m_s2 = accel_sum / samples;
  pose.t_start_ns = blocks[begin].t_first_ns;
  pose.t_end_ns = blocks[end - 1].t_last_ns;
  // Densities from the scatter of the block means: var(block mean) = density^2 / T_block, so
  // sum T_j (m_j - m)^2 / (K - 1) estimates density^2 whatever the block lengths.
  const std::size_t kept_blocks = end - begin;
  if (kept_blocks >= 3) {
    Eigen::Vector3d gyro_ss = Eigen::Vector3d::Zero();
    Eigen::Vector3d accel_ss = Eigen::Vector3d::Zero();
    for (std::size_t i = begin; i < end; ++i) {
      const Block& b = blocks[i];
      gyro_ss += b.duration_s * (b.gyro_mean - pose.gyro_mean_rad_s).cwiseAbs2();
      accel_ss += b.duration_s * (b.accel_mean - pose.accel_mean_m_s2).cwiseAbs2();
    }
    const double dof = static_cast<double>(kept_blocks - 1);
    pose.gyro_density_rad_sqrt_s = (gyro_ss / dof).cwiseSqrt();
    pose.accel_density_m_s_sqrt_s = (accel_ss / dof).cwiseSqrt();
    pose.noise_dof = static_cast<std::uint32_t>(kept_blocks - 1);
  }
  DetectorInterval accepted;
  accepted.kind = IntervalKind::kPose;
  accepted.t_start_s = static_cast<double>(pose.t_start_ns) / kNsPerS;
  accepted.t_end_s = static_cast<double>(pose.t_end_ns) / kNsPerS + last_period;
  accepted.pose = poses_.size();
  poses_.push_back(pose);
  intervals_.push_back(accepted);
}

double StaticDetector::gyro_variance_ratio() const noexcept { return median(gyro_ratios_); }

double StaticDetector::accel_variance_ratio() const noexcept { return median(accel_ratios_); }

std::vector<std::string> StaticDetector::rejection_summary() const {
  std::vector<std::string> lines;
  std::size_t short_count = 0;
  std::string short_list;
  std::size_t motion_count = 0;
  double motion_s = 0.0;
  std::vector<std::string> motion_reasons;
  std::size_t gap_count = 0;
  double gap_s = 0.0;
  for (const DetectorInterval& i : intervals_) {
    switch (i.kind) {
      case IntervalKind::kPose:
        break;
      case IntervalKind::kTooShort:
        if (++short_count <= kListedIntervals) {
          short_list += (short_list.empty() ? "" : ", ") +
                        format("at %.1f s for %.1f s", i.t_start_s, i.t_end_s - i.t_start_s);
        }
        break;
      case IntervalKind::kMotion:
        ++motion_count;
        motion_s += i.t_end_s - i.t_start_s;
        if (motion_reasons.size() < kListedIntervals &&
            std::find(motion_reasons.begin(), motion_reasons.end(), i.reason) ==
                motion_reasons.end()) {
          motion_reasons.push_back(i.reason);
        }
        break;
      case IntervalKind::kGap:
        ++gap_count;
        gap_s += i.t_end_s - i.t_start_s;
        break;
    }
  }
  if (short_count > 0) {
    lines.push_back(format("%.0f still interval(s) shorter than the %.1f s minimum pose (",
                           static_cast<double>(short_count), config_.min_pose_s) +
                    short_list + (short_count > kListedIntervals ? ", ...)" : ")") +
                    "; lower --min-pose or hold each pose longer");
  }
  if (motion_count > 0) {
    std::string reasons;
    for (const auto& r : motion_reasons) reasons += (reasons.empty() ? "" : "; ") + r;
    lines.push_back(format("%.0f interval(s) not still (%.1f s in all), e.g. ",
                           static_cast<double>(motion_count), motion_s) +
                    reasons);
  }
  if (gap_count > 0) {
    lines.push_back(format("%.0f gap(s) in the time stamps (%.1f s in all)",
                           static_cast<double>(gap_count), gap_s));
  }
  const double gyro_ratio = gyro_variance_ratio();
  const double accel_ratio = accel_variance_ratio();
  if (gyro_ratio > 0.5 * config_.variance_factor || accel_ratio > 0.5 * config_.variance_factor) {
    lines.push_back(
        format("the data is noisier than the noise model (median variance %.3g x "
               "(gyro), %.3g x (accel), limit %.3g x): measure the noise with "
               "`gyrocompass allan` and configure it",
               gyro_ratio, accel_ratio, config_.variance_factor));
  }
  return lines;
}

}  // namespace gyrocompass::estimator
