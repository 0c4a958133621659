#include "gyrocompass/tools/offline_alignment.hpp"

#include <cmath>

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
  estimator::Aligner aligner =
      config::make_aligner(config, estimator::EarthModel(config.latitude_deg, config.height_m));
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
        const double t_s = static_cast<double>(s.t_ns - first_t_ns) / common::kNsPerS;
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
