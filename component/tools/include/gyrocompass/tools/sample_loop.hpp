#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include "gyrocompass/estimator/static_aligner.hpp"
#include "gyrocompass/hal/imu_source.hpp"

namespace gyrocompass::tools {

/// HAL sample -> estimator input (same body frame and device time; valid = all status bits).
[[nodiscard]] estimator::ImuMeasurement measurement_of(const hal::ImuSample& sample) noexcept;

/// What read_all() saw.
struct ReadSummary {
  std::uint64_t samples = 0;   ///< samples delivered
  std::int64_t first_t_ns = 0; ///< device time of the first and last sample
  std::int64_t last_t_ns = 0;
  bool stopped = false;        ///< `stop` became true before the end
  bool limited = false;        ///< max_samples reached before the end
  /// Mean sample rate from the device time stamps [Hz]; the nominal rate with < 2 samples.
  double rate_hz = 0.0;
};

/// Reads `source` to its end (or `max_samples`, 0 = all), calling `on_sample` for each sample.
/// @throws std::runtime_error when nothing arrives for `stall_timeout` (naming the source and
///         the decoder counters) or when the source delivered no sample at all.
ReadSummary read_all(hal::ImuSource& source,
                     const std::function<void(const hal::ImuSample&)>& on_sample,
                     const std::atomic<bool>* stop = nullptr, std::uint64_t max_samples = 0,
                     std::chrono::milliseconds stall_timeout = std::chrono::seconds(10));

/// "frames_ok=... crc_errors=... ..." for messages.
[[nodiscard]] std::string counters_text(const hal::SourceHealth& health);

}  // namespace gyrocompass::tools
