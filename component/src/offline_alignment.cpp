#include "gyrocompass/component/offline_alignment.hpp"

#include <spdlog/fmt/fmt.h>

#include <stdexcept>
#include <thread>

#include "gyrocompass/component/imu_measurement.hpp"

namespace gyrocompass::component {

std::string counters_text(const hal::SourceHealth& h) {
  std::string text = fmt::format(
      "frames_ok={} crc_errors={} resyncs={} bytes_discarded={} sequence_gaps={} "
      "truncated_bytes={} parse_errors={} io_errors={}",
      h.frames_ok, h.crc_errors, h.resyncs, h.bytes_discarded, h.sequence_gaps, h.truncated_bytes,
      h.parse_errors, h.io_errors);
  if (!h.last_error.empty()) text += fmt::format(" last_error='{}'", h.last_error);
  return text;
}

OfflineAlignment align_recording(hal::ImuSource& source, const config::Config& config,
                                 const std::atomic<bool>* stop,
                                 std::chrono::milliseconds stall_timeout) {
  constexpr std::chrono::milliseconds kReadTimeout{100};
  estimator::StaticAligner aligner(config.alignment,
                                   estimator::EarthModel(config.latitude_deg, config.height_m));
  OfflineAlignment result;
  result.source_description = source.describe();
  result.latitude_deg = config.latitude_deg;
  result.height_m = config.height_m;
  result.window_s = config.alignment.window_s;

  hal::ImuSample sample;
  auto last_data = std::chrono::steady_clock::now();
  for (;;) {
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) {
      result.stopped = true;
      break;
    }
    const hal::ReadStatus status = source.read(sample, kReadTimeout);
    if (status == hal::ReadStatus::kSample) {
      aligner.add(to_measurement(sample));
      ++result.samples_read;
      last_data = std::chrono::steady_clock::now();
      continue;
    }
    if (status == hal::ReadStatus::kEndOfStream) break;
    if (status == hal::ReadStatus::kError) std::this_thread::sleep_for(kReadTimeout);
    if (std::chrono::steady_clock::now() - last_data > stall_timeout) {
      throw std::runtime_error(fmt::format("{}: no IMU data for {} s ({} samples so far; {})",
                                           result.source_description,
                                           std::chrono::duration<double>(stall_timeout).count(),
                                           result.samples_read, counters_text(source.health())));
    }
  }
  result.source_health = source.health();
  result.solution = aligner.solution();
  if (result.samples_read == 0 && !result.stopped) {
    throw std::runtime_error(fmt::format("no IMU samples decoded from {} ({})",
                                         result.source_description,
                                         counters_text(result.source_health)));
  }
  return result;
}

}  // namespace gyrocompass::component
