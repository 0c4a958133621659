#include "gyrocompass/estimator/allan/allan_accumulator.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "gyrocompass/common/range.hpp"

namespace gyrocompass::estimator {
namespace {

void require(bool ok, const char* field, double value, const char* range) {
  common::require_in_range(ok, "AllanAccumulator", field, value, range);
}

/// round(first * 2^(j / per_octave)) for j = 0, 1, ... while below `limit`, without repeats.
std::vector<std::size_t> log_spaced(std::size_t first, std::size_t limit, std::size_t per_octave) {
  std::vector<std::size_t> lags;
  for (std::size_t j = 0;; ++j) {
    const double value = static_cast<double>(first) *
                         std::exp2(static_cast<double>(j) / static_cast<double>(per_octave));
    const auto m = static_cast<std::size_t>(std::llround(value));
    if (m >= limit) break;
    if (lags.empty() || m > lags.back()) lags.push_back(m);
  }
  return lags;
}

}  // namespace

AllanAccumulator::AllanAccumulator(double sample_period_s, std::size_t channels,
                                   const AllanConfig& config)
    : period_s_(sample_period_s), channels_(channels), config_(config) {
  require(sample_period_s > 0.0 && std::isfinite(sample_period_s), "sample_period_s",
          sample_period_s, "(0, inf) s");
  require(channels >= 1 && channels <= 64, "channels", static_cast<double>(channels), "[1, 64]");
  require(config.base_lag >= 4 && config.base_lag <= 1024, "base_lag",
          static_cast<double>(config.base_lag), "[4, 1024]");
  require(config.points_per_octave >= 1 && config.points_per_octave <= 16 &&
              config.points_per_octave <= config.base_lag,
          "points_per_octave", static_cast<double>(config.points_per_octave),
          "[1, min(16, base_lag)]");
  require(config.min_clusters >= 2.0 && config.min_clusters <= 1e6, "min_clusters",
          config.min_clusters, "[2, 1e6]");
  const std::size_t K = config.base_lag;
  ring_size_ = 4 * K;  // holds theta_{n - 2m} .. theta_n for m < 2K
  levels_.resize(kMaxLevels);
  for (std::size_t L = 0; L < kMaxLevels; ++L) {
    Level& level = levels_[L];
    level.lags = L == 0 ? log_spaced(1, 2 * K, config.points_per_octave)
                        : log_spaced(K, 2 * K, config.points_per_octave);
    level.theta.assign(ring_size_ * channels, 0.0);
    level.theta_last.assign(channels, 0.0);
    level.sum_sq.assign(level.lags.size() * channels, 0.0);
    level.count.assign(level.lags.size(), 0);
    level.pending.assign(channels, 0.0);
  }
  offset_.assign(channels, 0.0);
  scratch_.assign(channels * kMaxLevels, 0.0);
}

void AllanAccumulator::add(std::span<const double> values) noexcept {
  assert(values.size() == channels_);
  if (samples_ == 0) std::copy(values.begin(), values.end(), offset_.begin());
  ++samples_;
  double* y = scratch_.data();
  for (std::size_t c = 0; c < channels_; ++c) y[c] = values[c] - offset_[c];
  push(0, y);
}

void AllanAccumulator::push(std::size_t level_index, const double* y) noexcept {
  Level& level = levels_[level_index];
  const std::size_t C = channels_;
  ++level.n;
  const std::size_t slot = static_cast<std::size_t>(level.n % ring_size_);
  double* theta_n = &level.theta[slot * C];
  for (std::size_t c = 0; c < C; ++c) {
    level.theta_last[c] += y[c];
    theta_n[c] = level.theta_last[c];
  }
  for (std::size_t j = 0; j < level.lags.size(); ++j) {
    const std::size_t m = level.lags[j];
    if (level.n < 2 * m) break;  // lags are increasing
    const double* theta_m = &level.theta[((level.n - m) % ring_size_) * C];
    const double* theta_2m = &level.theta[((level.n - 2 * m) % ring_size_) * C];
    double* sum = &level.sum_sq[j * C];
    for (std::size_t c = 0; c < C; ++c) {
      const double d = theta_n[c] - 2.0 * theta_m[c] + theta_2m[c];
      sum[c] += d * d;
    }
    ++level.count[j];
  }
  // Cascade: the mean of each pair of this level's values feeds the next level.
  if (level_index + 1 >= levels_.size()) return;
  if (!level.has_pending) {
    std::copy(y, y + C, level.pending.begin());
    level.has_pending = true;
    return;
  }
  level.has_pending = false;
  double* next = &scratch_[(level_index + 1) * C];
  for (std::size_t c = 0; c < C; ++c) next[c] = 0.5 * (level.pending[c] + y[c]);
  push(level_index + 1, next);
}

std::vector<AllanPoint> AllanAccumulator::curve() const {
  std::vector<AllanPoint> points;
  for (std::size_t L = 0; L < levels_.size(); ++L) {
    const Level& level = levels_[L];
    const double decimation = std::exp2(static_cast<double>(L));
    for (std::size_t j = 0; j < level.lags.size(); ++j) {
      if (level.count[j] == 0) continue;
      const auto m = static_cast<double>(level.lags[j]);
      const double clusters = static_cast<double>(level.n) / m;
      if (clusters < config_.min_clusters) continue;
      AllanPoint p;
      p.tau_s = m * decimation * period_s_;
      p.clusters = clusters;
      p.terms = level.count[j];
      p.relative_error = 1.0 / std::sqrt(2.0 * (clusters - 1.0));
      const double denominator = 2.0 * m * m * static_cast<double>(level.count[j]);
      for (std::size_t c = 0; c < channels_; ++c) {
        p.adev.push_back(std::sqrt(level.sum_sq[j * channels_ + c] / denominator));
      }
      points.push_back(std::move(p));
    }
  }
  std::sort(points.begin(), points.end(),
            [](const AllanPoint& a, const AllanPoint& b) { return a.tau_s < b.tau_s; });
  return points;
}

std::size_t AllanAccumulator::memory_bytes() const noexcept {
  std::size_t bytes = sizeof(*this) + (offset_.capacity() + scratch_.capacity()) * sizeof(double) +
                      levels_.capacity() * sizeof(Level);
  for (const Level& level : levels_) {
    bytes += level.lags.capacity() * sizeof(std::size_t) +
             (level.theta.capacity() + level.theta_last.capacity() + level.sum_sq.capacity() +
              level.pending.capacity()) *
                 sizeof(double) +
             level.count.capacity() * sizeof(std::uint64_t);
  }
  return bytes;
}

}  // namespace gyrocompass::estimator
