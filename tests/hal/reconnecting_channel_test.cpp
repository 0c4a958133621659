// ReconnectingChannel: losing a link, reopening with backoff, stalls; never kEnd, never past
// the caller's timeout, never a busy loop.
#include "gyrocompass/hal/reconnecting_channel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <deque>
#include <memory>
#include <thread>
#include <vector>

#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::hal {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

/// A link that plays scripted results, then waits out every timeout.
class FakeLink final : public ByteChannel {
 public:
  explicit FakeLink(std::deque<ChannelStatus> script, std::uint64_t can_errors = 0)
      : script_(std::move(script)), can_errors_(can_errors) {}
  ChannelRead read_some(std::span<std::uint8_t> buffer, milliseconds timeout) noexcept override {
    if (script_.empty()) {
      std::this_thread::sleep_for(timeout);
      return {ChannelStatus::kTimeout, 0};
    }
    const ChannelStatus status = script_.front();
    script_.pop_front();
    if (status == ChannelStatus::kData) {
      buffer[0] = 0xAB;
      return {ChannelStatus::kData, 1, 42};
    }
    return {status, 0};
  }
  std::string last_error() const override { return "fake link: device hung up"; }
  std::string describe() const override { return "fake link"; }
  void report_health(SourceHealth& health) const override {
    health.can_error_frames += can_errors_;
  }

 private:
  std::deque<ChannelStatus> script_;
  std::uint64_t can_errors_;
};

ReconnectOptions fast_options() {
  ReconnectOptions options;
  options.backoff_min = milliseconds(20);
  options.backoff_max = milliseconds(80);
  options.stall = milliseconds(0);
  options.stall_reopen = milliseconds(0);
  return options;
}

/// fast_options() with a reopen backoff from `min` to `max`.
ReconnectOptions backoff_options(milliseconds min, milliseconds max) {
  ReconnectOptions options = fast_options();
  options.backoff_min = min;
  options.backoff_max = max;
  return options;
}

/// A device that never comes back: every reopen counts in `attempts` and fails ("gone").
ChannelFactory dead_device(std::atomic<int>& attempts) {
  return [&attempts]() -> std::unique_ptr<ByteChannel> {
    ++attempts;
    throw SourceError("gone");
  };
}

long ms_since(Clock::time_point start) {
  return static_cast<long>(std::chrono::duration_cast<milliseconds>(Clock::now() - start).count());
}

TEST(ReconnectingChannel, LostLinkIsReopenedWithExponentialBackoff) {
  // GIVEN a link that delivers once then fails, and a device that is back on the third attempt
  std::atomic<int> attempts{0};
  ChannelFactory reopen = [&attempts]() -> std::unique_ptr<ByteChannel> {
    if (++attempts < 3) throw SourceError("cannot open serial port '/dev/ttyUSB0': No such file");
    return std::make_unique<FakeLink>(std::deque{ChannelStatus::kData});
  };
  ReconnectingChannel channel(
      std::make_unique<FakeLink>(std::deque{ChannelStatus::kData, ChannelStatus::kError}), reopen,
      fast_options());
  std::array<std::uint8_t, 16> buffer{};
  EXPECT_EQ(channel.read_some(buffer, milliseconds(100)).status, ChannelStatus::kData);
  EXPECT_EQ(channel.describe(), "fake link, reconnecting (backoff 20..80 ms)");

  // WHEN the link fails: kError once, state disconnected
  EXPECT_EQ(channel.read_some(buffer, milliseconds(100)).status, ChannelStatus::kError);
  EXPECT_EQ(channel.state(), DeviceState::kDisconnected);
  EXPECT_EQ(channel.last_error(), "fake link: device hung up");

  // THEN reopen attempts come after 20 ms, then 40 ms; each failure is a kError
  auto start = Clock::now();
  EXPECT_EQ(channel.read_some(buffer, milliseconds(1000)).status, ChannelStatus::kError);
  EXPECT_GE(ms_since(start), 19);
  EXPECT_EQ(channel.state(), DeviceState::kReconnecting);
  EXPECT_EQ(channel.last_error(), "cannot open serial port '/dev/ttyUSB0': No such file");
  start = Clock::now();
  EXPECT_EQ(channel.read_some(buffer, milliseconds(1000)).status, ChannelStatus::kError);
  EXPECT_GE(ms_since(start), 39);
  // AND the third attempt (after 80 ms) succeeds and the data flows without a restart
  start = Clock::now();
  const ChannelRead got = channel.read_some(buffer, milliseconds(1000));
  EXPECT_GE(ms_since(start), 79);
  EXPECT_EQ(got.status, ChannelStatus::kData);
  EXPECT_EQ(got.host_time_ns, 42);
  EXPECT_EQ(channel.state(), DeviceState::kConnected);

  SourceHealth health;
  channel.report_health(health);
  EXPECT_EQ(health.device_state, DeviceState::kConnected);
  EXPECT_EQ(health.disconnects, 1u);
  EXPECT_EQ(health.reconnect_failures, 2u);
  EXPECT_EQ(health.reconnects, 1u);
  EXPECT_EQ(attempts.load(), 3);
}

TEST(ReconnectingChannel, WaitingForTheNextAttemptNeverExceedsTheTimeout) {
  std::atomic<int> attempts{0};
  ReconnectingChannel channel(std::make_unique<FakeLink>(std::deque{ChannelStatus::kError}),
                              dead_device(attempts),
                              backoff_options(milliseconds(2000), milliseconds(2000)));
  std::array<std::uint8_t, 16> buffer{};
  EXPECT_EQ(channel.read_some(buffer, milliseconds(10)).status, ChannelStatus::kError);
  const auto start = Clock::now();
  EXPECT_EQ(channel.read_some(buffer, milliseconds(50)).status, ChannelStatus::kTimeout);
  EXPECT_GE(ms_since(start), 49);
  EXPECT_LT(ms_since(start), 500);
  EXPECT_EQ(channel.read_some(buffer, milliseconds(0)).status, ChannelStatus::kTimeout);
  EXPECT_EQ(attempts.load(), 0);
}

TEST(ReconnectingChannel, ADeadDeviceCostsFewAttemptsNotABusyLoop) {
  // GIVEN a device that never comes back, read in a loop like the component does for 1 s
  std::atomic<int> attempts{0};
  ReconnectingChannel channel(std::make_unique<FakeLink>(std::deque{ChannelStatus::kError}),
                              dead_device(attempts),
                              backoff_options(milliseconds(50), milliseconds(400)));
  std::array<std::uint8_t, 16> buffer{};
  int calls = 0;
  const auto start = Clock::now();
  while (Clock::now() - start < milliseconds(1000)) {
    (void)channel.read_some(buffer, milliseconds(100));
    ++calls;
  }
  // THEN attempts at 50, 150, 350, 750 ms: 4 (a 5th if the loop is late), and the loop slept
  EXPECT_GE(attempts.load(), 3);
  EXPECT_LE(attempts.load(), 5);
  EXPECT_LT(calls, 40);
}

TEST(ReconnectingChannel, SilenceIsAStallThenAReopen) {
  ReconnectOptions options = fast_options();
  options.stall = milliseconds(50);
  options.stall_reopen = milliseconds(150);
  std::atomic<int> attempts{0};
  ReconnectingChannel channel(
      std::make_unique<FakeLink>(std::deque{ChannelStatus::kData}),
      [&attempts]() -> std::unique_ptr<ByteChannel> {
        ++attempts;
        return std::make_unique<FakeLink>(std::deque{ChannelStatus::kData});
      },
      options);
  std::array<std::uint8_t, 16> buffer{};
  ASSERT_EQ(channel.read_some(buffer, milliseconds(10)).status, ChannelStatus::kData);
  // 60 ms of silence: stalled
  EXPECT_EQ(channel.read_some(buffer, milliseconds(60)).status, ChannelStatus::kTimeout);
  EXPECT_EQ(channel.state(), DeviceState::kStalled);
  // 150 ms of silence: the link is dropped (kError) and later reopened
  EXPECT_EQ(channel.read_some(buffer, milliseconds(100)).status, ChannelStatus::kError);
  EXPECT_EQ(channel.state(), DeviceState::kDisconnected);
  EXPECT_NE(channel.last_error().find("no data for"), std::string::npos);
  EXPECT_EQ(channel.read_some(buffer, milliseconds(200)).status, ChannelStatus::kData);
  EXPECT_EQ(attempts.load(), 1);
  SourceHealth health;
  channel.report_health(health);
  EXPECT_EQ(health.stalls, 1u);
  EXPECT_EQ(health.disconnects, 1u);
  EXPECT_EQ(health.reconnects, 1u);
  EXPECT_EQ(health.device_state, DeviceState::kConnected);
}

TEST(ReconnectingChannel, EndOfStreamIsALostLinkNotTheEnd) {
  ReconnectingChannel channel(
      std::make_unique<FakeLink>(std::deque{ChannelStatus::kEnd}),
      [] { return std::make_unique<FakeLink>(std::deque{ChannelStatus::kData}); }, fast_options());
  std::array<std::uint8_t, 16> buffer{};
  EXPECT_EQ(channel.read_some(buffer, milliseconds(10)).status, ChannelStatus::kError);
  EXPECT_EQ(channel.read_some(buffer, milliseconds(100)).status, ChannelStatus::kData);
}

TEST(ReconnectingChannel, LinkCountersAreSummedOverAllLinks) {
  ReconnectingChannel channel(
      std::make_unique<FakeLink>(std::deque{ChannelStatus::kError}, 3),
      [] { return std::make_unique<FakeLink>(std::deque<ChannelStatus>{}, 4); }, fast_options());
  std::array<std::uint8_t, 16> buffer{};
  SourceHealth before;
  channel.report_health(before);
  EXPECT_EQ(before.can_error_frames, 3u);
  EXPECT_EQ(channel.read_some(buffer, milliseconds(10)).status, ChannelStatus::kError);
  (void)channel.read_some(buffer, milliseconds(50));  // reopens
  SourceHealth after;
  channel.report_health(after);
  EXPECT_EQ(after.can_error_frames, 7u);
}

TEST(ReconnectingChannel, ConstructionNeedsALinkAndAFactory) {
  EXPECT_THROW(ReconnectingChannel(nullptr, [] { return std::unique_ptr<ByteChannel>(); }, {}),
               SourceError);
  EXPECT_THROW(ReconnectingChannel(std::make_unique<FakeLink>(std::deque<ChannelStatus>{}),
                                   ChannelFactory{}, {}),
               SourceError);
}

}  // namespace
}  // namespace gyrocompass::hal
