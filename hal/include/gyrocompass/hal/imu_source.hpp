#pragma once

#include <chrono>
#include <string>

#include "gyrocompass/hal/imu_sample.hpp"
#include "gyrocompass/hal/source_error.hpp"
#include "gyrocompass/hal/source_health.hpp"

namespace gyrocompass::hal {

/// Outcome of one read().
enum class ReadStatus {
  kSample,       ///< a sample was written to the output
  kTimeout,      ///< nothing arrived within the timeout; try again
  kEndOfStream,  ///< the source is exhausted (end of file, simulation over)
  kError,        ///< an I/O fault; health().last_error says what; the source may recover
};

/// An IMU backend (file playback, simulator; serial and SocketCAN later).
/// A constructed source is ready to read; construction throws SourceError instead of leaving a
/// half-open object. read() never throws: faults become a status and health counters.
class ImuSource {
 public:
  virtual ~ImuSource() = default;
  ImuSource() = default;
  ImuSource(const ImuSource&) = delete;
  ImuSource& operator=(const ImuSource&) = delete;

  /// Blocks at most `timeout` for the next sample.
  [[nodiscard]] virtual ReadStatus read(ImuSample& sample,
                                        std::chrono::milliseconds timeout) noexcept = 0;
  /// Snapshot of the counters.
  [[nodiscard]] virtual SourceHealth health() const = 0;
  /// Human-readable description, e.g. "kvh file capture.kvh @ 1000 Hz, delta".
  [[nodiscard]] virtual std::string describe() const = 0;
  /// Nominal output data rate [Hz].
  [[nodiscard]] virtual double nominal_rate_hz() const noexcept = 0;
};

}  // namespace gyrocompass::hal
