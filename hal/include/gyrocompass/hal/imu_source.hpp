#pragma once

#include <chrono>
#include <cstddef>
#include <span>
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

/// Outcome of one read_batch(): `count` samples were written to the front of the span, then
/// `status` ended the batch: kSample if the span was filled, otherwise the status of the read
/// that found no sample (kTimeout: nothing more ready, kEndOfStream, kError), which the caller
/// handles after the `count` samples as it would after read().
struct BatchRead {
  std::size_t count = 0;
  ReadStatus status = ReadStatus::kTimeout;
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
  /// Up to samples.size() samples at once: blocks at most `timeout` for the first, then takes
  /// only those ready without waiting (as read() with a zero timeout would). The same samples
  /// and statuses, in the same order, with the same counters, as the equivalent read() calls.
  /// An empty span gives {0, kTimeout}. Never throws. The default calls read(); sources
  /// override it where a batch saves per-sample work (locking, clock reads, virtual calls).
  [[nodiscard]] virtual BatchRead read_batch(std::span<ImuSample> samples,
                                             std::chrono::milliseconds timeout) noexcept {
    BatchRead result;
    while (result.count < samples.size()) {
      result.status =
          read(samples[result.count], result.count == 0 ? timeout : std::chrono::milliseconds(0));
      if (result.status != ReadStatus::kSample) return result;
      ++result.count;
    }
    return result;
  }
  /// Snapshot of the counters.
  [[nodiscard]] virtual SourceHealth health() const = 0;
  /// Human-readable description, e.g. "kvh file capture.kvh @ 1000 Hz, delta".
  [[nodiscard]] virtual std::string describe() const = 0;
  /// Nominal output data rate [Hz].
  [[nodiscard]] virtual double nominal_rate_hz() const noexcept = 0;
};

}  // namespace gyrocompass::hal
