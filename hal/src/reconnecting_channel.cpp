#include "gyrocompass/hal/reconnecting_channel.hpp"

#include <algorithm>
#include <exception>
#include <thread>
#include <utility>

#include "gyrocompass/hal/pacer.hpp"
#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::hal {
namespace {

/// The link-level fields an inner channel may report.
void merge_link_health(SourceHealth& into, const SourceHealth& from) {
  into.can_error_frames += from.can_error_frames;
  into.can_dropped_messages += from.can_dropped_messages;
  into.can_ignored_frames += from.can_ignored_frames;
  if (!from.can_last_error.empty()) into.can_last_error = from.can_last_error;
  if (from.bit.queried) into.bit = from.bit;
}

}  // namespace

ReconnectingChannel::ReconnectingChannel(std::unique_ptr<ByteChannel> first, ChannelFactory reopen,
                                         const ReconnectOptions& options)
    : reopen_(std::move(reopen)),
      options_(options),
      backoff_(options.backoff_min, options.backoff_max),
      link_(std::move(first)) {
  if (!link_) throw SourceError("ReconnectingChannel: no open link given");
  if (!reopen_) throw SourceError("ReconnectingChannel: no way to reopen the link given");
  description_ = link_->describe() + ", reconnecting (backoff " +
                 std::to_string(backoff_.min().count()) + ".." +
                 std::to_string(backoff_.max().count()) + " ms)";
  last_data_ = Clock::now();
  next_attempt_ = last_data_;
}

void ReconnectingChannel::drop(std::string reason, Clock::time_point now) noexcept {
  const std::lock_guard lock(mutex_);
  try {
    link_->report_health(carried_);
  } catch (...) {  // out of memory: the link's counters are lost, the link still goes
  }
  link_.reset();
  ++disconnects_;
  state_ = DeviceState::kDisconnected;
  last_error_ = std::move(reason);
  next_attempt_ = now + backoff_.next();
}

bool ReconnectingChannel::try_reopen() noexcept {
  std::unique_ptr<ByteChannel> link;
  std::string failure;
  try {
    link = reopen_();
    if (!link) failure = "reopening returned no link";
  } catch (const std::exception& e) {
    try {
      failure = e.what();
    } catch (...) {
    }
  } catch (...) {
    failure = "reopening failed";
  }
  const std::lock_guard lock(mutex_);
  if (!link) {
    ++reconnect_failures_;
    state_ = DeviceState::kReconnecting;
    last_error_ = std::move(failure);
    // The backoff counts from the end of the failed attempt: an open that took long (a slow
    // driver, an exception unwound under a sanitizer) does not shorten the wait before the next.
    next_attempt_ = Clock::now() + backoff_.next();
    return false;
  }
  link_ = std::move(link);
  ++reconnects_;
  state_ = DeviceState::kConnected;
  backoff_.reset();
  last_data_ = Clock::now();
  return true;
}

ChannelRead ReconnectingChannel::read_some(std::span<std::uint8_t> buffer,
                                           std::chrono::milliseconds timeout) noexcept {
  const auto start = Clock::now();
  const auto deadline = Pacer::deadline_after(timeout);
  if (!link_) {
    if (start < next_attempt_) {
      std::this_thread::sleep_until(std::min(deadline, next_attempt_));
      if (Clock::now() < next_attempt_) return {ChannelStatus::kTimeout, 0};
    }
    if (!try_reopen()) return {ChannelStatus::kError, 0};
  }

  const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - Clock::now());
  const ChannelRead got = link_->read_some(buffer, std::max(left, std::chrono::milliseconds(0)));
  const auto now = Clock::now();
  switch (got.status) {
    case ChannelStatus::kData: {
      last_data_ = now;
      const std::lock_guard lock(mutex_);
      state_ = DeviceState::kConnected;
      return got;
    }
    case ChannelStatus::kTimeout: {
      const auto silent = now - last_data_;
      if (options_.stall_reopen.count() > 0 && silent >= options_.stall_reopen) {
        std::string reason;
        try {
          reason = "no data for " +
                   std::to_string(
                       std::chrono::duration_cast<std::chrono::milliseconds>(silent).count()) +
                   " ms; reopening";
        } catch (...) {
        }
        drop(std::move(reason), now);
        return {ChannelStatus::kError, 0};
      }
      if (options_.stall.count() > 0 && silent >= options_.stall) {
        const std::lock_guard lock(mutex_);
        if (state_ == DeviceState::kConnected) {
          state_ = DeviceState::kStalled;
          ++stalls_;
        }
      }
      return got;
    }
    case ChannelStatus::kEnd:
    case ChannelStatus::kError: {
      std::string reason;
      try {
        reason = link_->last_error();
        if (reason.empty()) reason = "end of stream";
      } catch (...) {
      }
      drop(std::move(reason), now);
      return {ChannelStatus::kError, 0};
    }
  }
  return {ChannelStatus::kError, 0};
}

std::string ReconnectingChannel::last_error() const {
  const std::lock_guard lock(mutex_);
  return last_error_;
}

DeviceState ReconnectingChannel::state() const {
  const std::lock_guard lock(mutex_);
  return state_;
}

void ReconnectingChannel::report_health(SourceHealth& health) const {
  const std::lock_guard lock(mutex_);
  SourceHealth links = carried_;
  if (link_) link_->report_health(links);
  merge_link_health(health, links);
  health.device_state = state_;
  health.disconnects += disconnects_;
  health.reconnects += reconnects_;
  health.reconnect_failures += reconnect_failures_;
  health.stalls += stalls_;
}

}  // namespace gyrocompass::hal
