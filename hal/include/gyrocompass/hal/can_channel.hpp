#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <span>
#include <string>

#include "gyrocompass/hal/byte_channel.hpp"
#include "gyrocompass/hal/can_format_a_decoder.hpp"
#include "gyrocompass/hal/can_mapping.hpp"

namespace gyrocompass::hal {

/// What a CanChannel listens to.
struct CanChannelOptions {
  std::string interface;     ///< network interface, e.g. "can0" (1..15 characters)
  CanMappingConfig mapping;  ///< identifiers and layout
  bool fd = false;           ///< accept CAN FD frames (CAN_RAW_FD_FRAMES); required by kFd
};

/// ByteChannel over SocketCAN: a CAN_RAW socket bound to one interface, with kernel ID filters
/// for the mapping's identifiers and every error class subscribed (CAN_RAW_ERR_FILTER), CAN FD
/// frames enabled when asked. Each record (struct can_frame, 16 bytes, or struct canfd_frame,
/// 72 bytes) goes through a CanFormatADecoder; the Format A messages it completes are the bytes
/// read_some() returns (host_time_ns set), so the usual KvhDecoder checks them.
/// Error frames (CAN_ERR_FLAG) are counted with their class, never returned; RTR frames and
/// records of another size are ignored and counted; frames of other identifiers are ignored in
/// user space as well (a second line of defence, and the only one on an injected descriptor).
/// Faults (interface down: ENETDOWN, a closed peer) are kError; reopening is the job of a
/// ReconnectingChannel. read_some() from one thread; report_health() from any.
class CanChannel final : public ByteChannel {
 public:
  /// Opens a CAN_RAW socket on options.interface. Throws SourceError naming the interface and
  /// the reason (SocketCAN missing, no such interface, CAN FD not supported by the interface).
  explicit CanChannel(const CanChannelOptions& options);
  /// Adopts `fd` (owned from now on): any descriptor that delivers one can_frame / canfd_frame
  /// per read, e.g. an AF_UNIX SOCK_SEQPACKET socket in tests. Throws SourceError if fd < 0.
  CanChannel(int fd, const CanChannelOptions& options);
  ~CanChannel() override;

  [[nodiscard]] ChannelRead read_some(std::span<std::uint8_t> buffer,
                                      std::chrono::milliseconds timeout) noexcept override;
  [[nodiscard]] std::string last_error() const override { return last_error_; }
  /// "can 'can0' fd mapping id 0x0a0 (CAN FD)".
  [[nodiscard]] std::string describe() const override { return description_; }
  /// can_error_frames, can_dropped_messages, can_ignored_frames, can_last_error.
  void report_health(SourceHealth& health) const override;

 private:
  /// Handles one record; appends a completed message at `out`; returns bytes appended.
  std::size_t handle_record(const std::uint8_t* record, std::size_t size,
                            std::uint8_t* out) noexcept;
  void set_error(const char* what, int error) noexcept;
  void describe_channel();

  int fd_ = -1;
  CanChannelOptions options_;
  CanFormatADecoder decoder_;
  std::string description_;
  std::string last_error_;
  std::atomic<std::uint64_t> error_frames_{0};
  std::atomic<std::uint64_t> dropped_{0};
  std::atomic<std::uint64_t> ignored_{0};
  std::atomic<std::uint64_t> records_ignored_{0};
  mutable std::mutex error_class_mutex_;
  std::string error_class_;
};

/// Text of the error classes set in a CAN error frame's identifier, e.g. "bus-off+controller".
[[nodiscard]] std::string can_error_class_text(std::uint32_t can_id);

}  // namespace gyrocompass::hal
