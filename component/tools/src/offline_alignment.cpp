#include "gyrocompass/tools/offline_alignment.hpp"

#include <cmath>
#include <stdexcept>

#include "gyrocompass/common/units.hpp"
#include "gyrocompass/runtime/imu_measurement.hpp"
#include "gyrocompass/tools/sample_loop.hpp"

namespace gyrocompass::tools {

const char* to_string(AlignEnd end) noexcept {
  switch (end) {
    case AlignEnd::kEndOfStream:
      return "end of stream";
    case AlignEnd::kAligned:
      return "aligned";
    case AlignEnd::kDuration:
      return "duration";
    case AlignEnd::kStopped:
      return "stopped";
  }
  return "?";
}

OfflineAlignment align_recording(hal::ImuSource& source, const config::Config& config,
                                 const std::atomic<bool>* stop,
                                 std::chrono::milliseconds stall_timeout,
                                 const AlignOptions& options) {
  const estimator::EarthModel earth(config.latitude_deg, config.height_m);
  estimator::Aligner aligner = [&] {
    if (config.alignment_method != estimator::AlignmentMethod::kFilter) {
      if (options.aiding != nullptr) {
        throw std::invalid_argument(
            "aiding data (--velocity, --depth) needs the filter method, not triad");
      }
      return config::make_aligner(config, earth);
    }
    estimator::FilterConfig filter = config::filter_config(config);
    if (options.adjust_filter) options.adjust_filter(filter);
    return estimator::Aligner(filter, earth);
  }();
  OfflineAlignment result;
  result.method = aligner.method();
  result.source_description = source.describe();
  result.latitude_deg = config.latitude_deg;
  result.height_m = config.height_m;
  result.window_s = config.alignment.window_s;

  // read_all() watches one flag: ours, set from the caller's or by the options.
  std::atomic<bool> halt{false};
  bool have_first = false;
  std::int64_t first_t_ns = 0;
  double next_every_s = options.every_s;
  double next_progress_s = 1.0;
  double next_navigation_s = 0.0;
  std::int64_t last_t_ns = 0;
  std::int64_t navigation_written_t_ns = -1;
  const auto navigate = [&](std::int64_t t_ns, estimator::AlignmentState state) {
    const estimator::NavigationSolution* navigation = aligner.navigation();
    if (navigation == nullptr || !options.on_navigation) return;
    options.on_navigation(t_ns, state, *navigation);
    navigation_written_t_ns = t_ns;
  };
  AlignmentSnapshot snapshot;
  const auto snap = [&](double t_s) -> const AlignmentSnapshot& {
    snapshot.t_s = t_s;
    snapshot.solution = aligner.solution();
    const estimator::FilterStatus* status = aligner.filter_status();
    snapshot.has_filter = status != nullptr;
    if (status != nullptr) snapshot.filter = *status;
    return snapshot;
  };
  const ReadSummary summary = read_all(
      source,
      [&](const hal::ImuSample& s) {
        if (!have_first) {
          have_first = true;
          first_t_ns = s.t_ns;
        }
        const estimator::AlignmentState state = aligner.add(runtime::to_measurement(s));
        if (options.aiding != nullptr) options.aiding->feed_until(s.t_ns, aligner);
        last_t_ns = s.t_ns;
        const double t_s = static_cast<double>(s.t_ns - first_t_ns) / common::kNsPerS;
        if (options.navigation_every_s > 0.0 && t_s >= next_navigation_s) {
          navigate(s.t_ns, state);
          next_navigation_s =
              (std::floor(t_s / options.navigation_every_s) + 1.0) * options.navigation_every_s;
        }
        if (options.every_s > 0.0 && options.on_every) {
          while (t_s >= next_every_s) {
            options.on_every(snap(next_every_s));
            next_every_s += options.every_s;
          }
        }
        if (options.on_progress && t_s >= next_progress_s) {
          options.on_progress(snap(t_s));
          next_progress_s = std::floor(t_s) + 1.0;
        }
        if (stop != nullptr && stop->load(std::memory_order_relaxed)) {
          result.end = AlignEnd::kStopped;
          halt.store(true, std::memory_order_relaxed);
        } else if (options.until_aligned && estimator::is_aligned(state)) {
          result.end = AlignEnd::kAligned;
          halt.store(true, std::memory_order_relaxed);
        } else if (options.duration_s > 0.0 && t_s >= options.duration_s) {
          result.end = AlignEnd::kDuration;
          halt.store(true, std::memory_order_relaxed);
        }
      },
      &halt, 0, stall_timeout);
  if (options.navigation_every_s > 0.0 && navigation_written_t_ns != last_t_ns) {
    navigate(last_t_ns, aligner.solution().state);
  }
  if (options.aiding != nullptr) {
    options.aiding->finish();
    result.has_velocity_file = options.aiding->has_velocity();
    result.has_depth_file = options.aiding->has_depth();
    result.velocity_file = options.aiding->velocity_counters();
    result.depth_file = options.aiding->depth_counters();
  }
  if (const estimator::NavigationSolution* navigation = aligner.navigation()) {
    result.has_navigation = true;
    result.navigation = *navigation;
  }
  result.samples_read = summary.samples;
  result.duration_s = static_cast<double>(summary.last_t_ns - summary.first_t_ns) / common::kNsPerS;
  result.stopped = result.end == AlignEnd::kStopped;
  result.source_health = source.health();
  result.solution = aligner.solution();
  const estimator::FilterStatus* status = aligner.filter_status();
  result.has_filter = status != nullptr;
  if (status != nullptr) result.filter = *status;
  return result;
}

}  // namespace gyrocompass::tools
