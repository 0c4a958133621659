#include "gyrocompass/tools/offline_alignment.hpp"

#include "gyrocompass/runtime/imu_measurement.hpp"
#include "gyrocompass/tools/sample_loop.hpp"

namespace gyrocompass::tools {

OfflineAlignment align_recording(hal::ImuSource& source, const config::Config& config,
                                 const std::atomic<bool>* stop,
                                 std::chrono::milliseconds stall_timeout) {
  estimator::StaticAligner aligner(config.alignment,
                                   estimator::EarthModel(config.latitude_deg, config.height_m));
  OfflineAlignment result;
  result.source_description = source.describe();
  result.latitude_deg = config.latitude_deg;
  result.height_m = config.height_m;
  result.window_s = config.alignment.window_s;

  const ReadSummary summary = read_all(
      source, [&](const hal::ImuSample& s) { aligner.add(runtime::to_measurement(s)); }, stop, 0,
      stall_timeout);
  result.samples_read = summary.samples;
  result.stopped = summary.stopped;
  result.source_health = source.health();
  result.solution = aligner.solution();
  return result;
}

}  // namespace gyrocompass::tools
