#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <string>

#include "gyrocompass/hal/byte_channel.hpp"
#include "gyrocompass/hal/device_state.hpp"
#include "gyrocompass/hal/reconnect_backoff.hpp"

namespace gyrocompass::hal {

/// When a ReconnectingChannel gives up on a link and how it retries.
struct ReconnectOptions {
  std::chrono::milliseconds backoff_min{100};    ///< first retry delay [ms], [1, 60000]
  std::chrono::milliseconds backoff_max{5000};   ///< retry delay cap [ms], [backoff_min, 600000]
  std::chrono::milliseconds stall{200};          ///< no bytes this long: kStalled [ms]; 0 = off
  std::chrono::milliseconds stall_reopen{2000};  ///< no bytes this long: reopen [ms]; 0 = never
};

/// Opens a fresh link to the device; throws (SourceError) when it cannot.
using ChannelFactory = std::function<std::unique_ptr<ByteChannel>()>;

/// Keeps a live device's link up: wraps the open channel and, when it fails (kError, kEnd: an
/// unplugged USB adapter, EIO, hang-up, a CAN interface going down) or stays silent for
/// stall_reopen, drops it and reopens through the factory with exponential backoff. It never
/// reports kEnd, never blocks past the caller's timeout and never spins: while the link is down
/// read_some() sleeps until the next attempt or the deadline, whichever is first.
/// Statuses: kError once when the link is lost and once per failed reopen (last_error() says
/// why), kTimeout while waiting; kData as soon as a reopened link delivers.
/// Health: device_state, disconnects, reconnects, reconnect_failures, stalls, plus what the
/// inner channels report (their counters summed over all links).
/// read_some() from one thread; report_health(), describe() from any.
class ReconnectingChannel final : public ByteChannel {
 public:
  /// `first` is the link opened at construction (non-null); `reopen` opens later ones.
  /// Throws SourceError if either is missing.
  ReconnectingChannel(std::unique_ptr<ByteChannel> first, ChannelFactory reopen,
                      const ReconnectOptions& options);

  [[nodiscard]] ChannelRead read_some(std::span<std::uint8_t> buffer,
                                      std::chrono::milliseconds timeout) noexcept override;
  /// Why the link was lost or the last reopen failed.
  [[nodiscard]] std::string last_error() const override;
  /// "<first link>, reconnecting (backoff 100..5000 ms)".
  [[nodiscard]] std::string describe() const override { return description_; }
  void report_health(SourceHealth& health) const override;

  /// Current link state.
  [[nodiscard]] DeviceState state() const;

 private:
  using Clock = std::chrono::steady_clock;
  /// Drops the link: kDisconnected, disconnects++, next attempt after the backoff.
  void drop(std::string reason, Clock::time_point now) noexcept;
  /// Tries to reopen; true on success.
  bool try_reopen() noexcept;

  ChannelFactory reopen_;
  ReconnectOptions options_;
  ReconnectBackoff backoff_;
  std::string description_;
  std::unique_ptr<ByteChannel> link_;  // null while disconnected; replaced only by read_some()
  Clock::time_point last_data_;
  Clock::time_point next_attempt_;
  mutable std::mutex mutex_;  // guards everything below and link_ replacement
  DeviceState state_ = DeviceState::kConnected;
  SourceHealth carried_;  // counters of links already dropped
  std::uint64_t disconnects_ = 0;
  std::uint64_t reconnects_ = 0;
  std::uint64_t reconnect_failures_ = 0;
  std::uint64_t stalls_ = 0;
  std::string last_error_;
};

}  // namespace gyrocompass::hal
