#include "gyrocompass/hal/frame_rate_estimator.hpp"

#include <algorithm>
#include <cmath>

#include "gyrocompass/common/units.hpp"

namespace gyrocompass::hal {
namespace {

constexpr double kSecondsPerNanosecond = 1e-9;
// Outliers in a row, as a time span, after which the line is taken to have moved.
constexpr double kOutlierRunS = 0.5;
constexpr double kMinOutlierRun = 10.0;
// Points of a segment before outliers are gated against it (its intercept must settle).
constexpr double kMinGateWeight = 10.0;

double clamp(double value, double low, double high) noexcept {
  return std::isfinite(value) ? std::clamp(value, low, high) : low;
}

}  // namespace

FrameRateEstimator::FrameRateEstimator(const FrameRateEstimatorConfig& config) noexcept
    : config_(config) {
  config_.nominal_rate_hz = clamp(config_.nominal_rate_hz, 1e-3, common::kMaxImuRate_hz);
  config_.window_s = clamp(config_.window_s, 1.0, 3600.0);
  config_.min_span_s = clamp(config_.min_span_s, 0.1, 600.0);
  config_.max_deviation = clamp(config_.max_deviation, 1e-6, 0.999);
  config_.outlier_s = clamp(config_.outlier_s, 1e-6, 3600.0);
  tau_frames_ = config_.window_s * config_.nominal_rate_hz;
  // Uniform frames over N: sxx = N (N^2 - 1) / 12 ~ N^3 / 12; forgetting lowers what a long run
  // reaches (to about tau^3 / 4 .. tau^3 / 2), so the threshold is also capped below that.
  const double span_frames = config_.min_span_s * config_.nominal_rate_hz;
  min_sxx_ = std::min(span_frames * span_frames * span_frames / 12.0,
                      tau_frames_ * tau_frames_ * tau_frames_ / 8.0);
}

void FrameRateEstimator::decay(double frames) noexcept {
  const double lambda = std::exp(-frames / tau_frames_);
  for (Moments* m : {&closed_, &current_}) {
    m->weight *= lambda;
    m->sxx *= lambda;
    m->sxy *= lambda;
    m->syy *= lambda;
  }
}

void FrameRateEstimator::start_segment(std::int64_t frame_index, std::int64_t arrival_ns) noexcept {
  new_segment();
  in_segment_ = true;
  x0_ = frame_index;
  y0_ns_ = arrival_ns;
  mean_x_ = 0.0;
  mean_y_ = 0.0;
  last_x_ = 0.0;
  current_ = {1.0, 0.0, 0.0, 0.0};
  outlier_run_ = 0;
  ++fitted_;
}

void FrameRateEstimator::new_segment() noexcept {
  closed_.weight += current_.weight;
  closed_.sxx += current_.sxx;
  closed_.sxy += current_.sxy;
  closed_.syy += current_.syy;
  current_ = {};
  in_segment_ = false;
}

void FrameRateEstimator::add(std::int64_t frame_index, std::int64_t arrival_ns) noexcept {
  if (!in_segment_ || frame_index <= x0_ + static_cast<std::int64_t>(last_x_)) {
    start_segment(frame_index, arrival_ns);
    return;
  }
  const double x = static_cast<double>(frame_index - x0_);
  const double y = static_cast<double>(arrival_ns - y0_ns_) * kSecondsPerNanosecond;

  const double slope = slope_s();
  if (slope > 0.0 && valid() && current_.weight >= kMinGateWeight) {
    const double predicted = mean_y_ + slope * (x - mean_x_);
    if (std::abs(y - predicted) > config_.outlier_s) {
      ++outliers_;
      ++outlier_run_;
      const double run_limit = std::max(kMinOutlierRun, kOutlierRunS * config_.nominal_rate_hz);
      if (static_cast<double>(outlier_run_) > run_limit) start_segment(frame_index, arrival_ns);
      return;
    }
  }
  outlier_run_ = 0;

  decay(x - last_x_);
  last_x_ = x;
  current_.weight += 1.0;
  const double dx = x - mean_x_;
  const double dy = y - mean_y_;
  mean_x_ += dx / current_.weight;
  mean_y_ += dy / current_.weight;
  current_.sxx += dx * (x - mean_x_);
  current_.sxy += dx * (y - mean_y_);
  current_.syy += dy * (y - mean_y_);
  ++fitted_;
}

double FrameRateEstimator::slope_s() const noexcept {
  const double sxx = closed_.sxx + current_.sxx;
  if (!(sxx > 0.0)) return 0.0;
  return (closed_.sxy + current_.sxy) / sxx;
}

bool FrameRateEstimator::has_span() const noexcept {
  return closed_.sxx + current_.sxx >= min_sxx_;
}

bool FrameRateEstimator::implausible() const noexcept {
  if (!has_span()) return false;
  const double slope = slope_s();
  if (!(slope > 0.0)) return true;
  return std::abs(1.0 / (slope * config_.nominal_rate_hz) - 1.0) > config_.max_deviation;
}

bool FrameRateEstimator::valid() const noexcept { return has_span() && !implausible(); }

double FrameRateEstimator::measured_rate_hz() const noexcept {
  return valid() ? 1.0 / slope_s() : 0.0;
}

double FrameRateEstimator::period_s() const noexcept {
  return valid() ? slope_s() : 1.0 / config_.nominal_rate_hz;
}

double FrameRateEstimator::residual_rms_s() const noexcept {
  const double weight = closed_.weight + current_.weight;
  const double sxx = closed_.sxx + current_.sxx;
  if (!(weight > 1.0) || !(sxx > 0.0)) return 0.0;
  const double sxy = closed_.sxy + current_.sxy;
  const double residual = (closed_.syy + current_.syy) - sxy * sxy / sxx;
  return residual > 0.0 ? std::sqrt(residual / weight) : 0.0;
}

}  // namespace gyrocompass::hal
