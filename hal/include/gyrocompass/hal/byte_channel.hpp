#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "gyrocompass/hal/source_health.hpp"

namespace gyrocompass::hal {

/// Outcome of one ByteChannel::read_some().
enum class ChannelStatus { kData, kTimeout, kEnd, kError };

/// Result of ByteChannel::read_some(): what happened and how many bytes arrived.
struct ChannelRead {
  ChannelStatus status = ChannelStatus::kTimeout;
  std::size_t bytes = 0;  ///< bytes written to the buffer (only with kData)
  /// Host std::chrono::steady_clock time at which the bytes arrived [ns since its epoch], set by
  /// live transports (serial, CAN) with kData; 0 = not a live transport (file, simulator), whose
  /// arrival times say nothing about the device clock.
  std::int64_t host_time_ns = 0;
};

/// A raw byte transport carrying a KVH stream: a file, the simulator, a serial port, a CAN
/// interface (reassembled into Format A bytes). Bytes go to the same KvhDecoder whatever the
/// transport.
class ByteChannel {
 public:
  virtual ~ByteChannel() = default;
  ByteChannel() = default;
  ByteChannel(const ByteChannel&) = delete;
  ByteChannel& operator=(const ByteChannel&) = delete;

  /// Reads up to buffer.size() bytes, blocking at most `timeout`. Never throws.
  [[nodiscard]] virtual ChannelRead read_some(std::span<std::uint8_t> buffer,
                                              std::chrono::milliseconds timeout) noexcept = 0;
  /// Text of the last kError, empty otherwise.
  [[nodiscard]] virtual std::string last_error() const = 0;
  /// Human-readable transport description, e.g. "file 'capture.kvh'".
  [[nodiscard]] virtual std::string describe() const = 0;
  /// Adds the transport's own health to `health`: counters are added (+=), states (device
  /// state, BIT, CAN error class) are set only by channels that know them. Default: nothing.
  /// May be called from another thread than read_some(); implementations make that safe.
  virtual void report_health(SourceHealth& health) const { (void)health; }
};

}  // namespace gyrocompass::hal
