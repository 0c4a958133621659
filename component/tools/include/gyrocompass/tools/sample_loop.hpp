#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include "gyrocompass/hal/imu_source.hpp"

namespace gyrocompass::tools {

/// What read_all() saw.
struct ReadSummary {
  std::uint64_t samples = 0;    ///< samples delivered
  std::int64_t first_t_ns = 0;  ///< device time of the first and last sample
  std::int64_t last_t_ns = 0;
  bool stopped = false;  ///< `stop` became true before the end
  bool limited = false;  ///< max_samples reached before the end
  /// Mean sample rate from the device time stamps [Hz]; the nominal rate with < 2 samples.
  double rate_hz = 0.0;
};

/// The one read loop of the offline jobs (align, calibrate, allan, bearing): reads `source` to
/// its end (or `max_samples`, 0 = all), calling `on_sample` for each sample. Stops early when
/// `stop` becomes true. A read error waits one read timeout (100 ms) before the next read.
/// @throws std::runtime_error when nothing arrives for `stall_timeout` (naming the source and
///         the decoder counters) or when the source delivered no sample at all.
ReadSummary read_all(hal::ImuSource& source,
                     const std::function<void(const hal::ImuSample&)>& on_sample,
                     const std::atomic<bool>* stop = nullptr, std::uint64_t max_samples = 0,
                     std::chrono::milliseconds stall_timeout = std::chrono::seconds(10));

/// "frames_ok=0 crc_errors=0 resyncs=1 bytes_discarded=4096 sequence_gaps=0 truncated_bytes=0
/// parse_errors=0 io_errors=0[ last_error='...']" (the decoder counters, for messages and logs).
[[nodiscard]] std::string counters_text(const hal::SourceHealth& health);

}  // namespace gyrocompass::tools
