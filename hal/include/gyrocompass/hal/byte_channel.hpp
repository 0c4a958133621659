#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace gyrocompass::hal {

/// Outcome of one ByteChannel::read_some().
enum class ChannelStatus { kData, kTimeout, kEnd, kError };

/// Result of ByteChannel::read_some(): what happened and how many bytes arrived.
struct ChannelRead {
  ChannelStatus status = ChannelStatus::kTimeout;
  std::size_t bytes = 0;  ///< bytes written to the buffer (only with kData)
};

/// A raw byte transport carrying a KVH stream: a file, the simulator, later a serial port or a
/// CAN reassembler. Bytes go to the same KvhDecoder whatever the transport.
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
};

}  // namespace gyrocompass::hal
