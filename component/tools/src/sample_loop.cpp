#include "gyrocompass/tools/sample_loop.hpp"

#include <stdexcept>
#include <thread>

#include "gyrocompass/common/text.hpp"

namespace gyrocompass::tools {

std::string counters_text(const hal::SourceHealth& h) {
  std::string text = "frames_ok=" + std::to_string(h.frames_ok) +
                     " crc_errors=" + std::to_string(h.crc_errors) +
                     " resyncs=" + std::to_string(h.resyncs) +
                     " bytes_discarded=" + std::to_string(h.bytes_discarded) +
                     " sequence_gaps=" + std::to_string(h.sequence_gaps) +
                     " truncated_bytes=" + std::to_string(h.truncated_bytes) +
                     " parse_errors=" + std::to_string(h.parse_errors) +
                     " io_errors=" + std::to_string(h.io_errors);
  if (!h.last_error.empty()) text += " last_error='" + h.last_error + "'";
  return text;
}

ReadSummary read_all(hal::ImuSource& source,
                     const std::function<void(const hal::ImuSample&)>& on_sample,
                     const std::atomic<bool>* stop, std::uint64_t max_samples,
                     std::chrono::milliseconds stall_timeout) {
  constexpr std::chrono::milliseconds kReadTimeout{100};
  ReadSummary summary;
  hal::ImuSample sample;
  auto last_data = std::chrono::steady_clock::now();
  for (;;) {
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) {
      summary.stopped = true;
      break;
    }
    if (max_samples != 0 && summary.samples >= max_samples) {
      summary.limited = true;
      break;
    }
    const hal::ReadStatus status = source.read(sample, kReadTimeout);
    if (status == hal::ReadStatus::kSample) {
      if (summary.samples == 0) summary.first_t_ns = sample.t_ns;
      summary.last_t_ns = sample.t_ns;
      ++summary.samples;
      on_sample(sample);
      last_data = std::chrono::steady_clock::now();
      continue;
    }
    if (status == hal::ReadStatus::kEndOfStream) break;
    if (status == hal::ReadStatus::kError) std::this_thread::sleep_for(kReadTimeout);
    if (std::chrono::steady_clock::now() - last_data > stall_timeout) {
      throw std::runtime_error(common::format("%s: no IMU data for %g s (%llu samples so far; %s)",
                                              source.describe().c_str(),
                                              std::chrono::duration<double>(stall_timeout).count(),
                                              static_cast<unsigned long long>(summary.samples),
                                              counters_text(source.health()).c_str()));
    }
  }
  if (summary.samples == 0 && !summary.stopped) {
    throw std::runtime_error("no IMU samples decoded from " + source.describe() + " (" +
                             counters_text(source.health()) + ")");
  }
  summary.rate_hz = source.nominal_rate_hz();
  if (summary.samples >= 2 && summary.last_t_ns > summary.first_t_ns) {
    summary.rate_hz = static_cast<double>(summary.samples - 1) * 1e9 /
                      static_cast<double>(summary.last_t_ns - summary.first_t_ns);
  }
  return summary;
}

}  // namespace gyrocompass::tools
