// KvhStreamSource on a live channel: the measured rate replaces the declared one for t_ns and
// delta -> rate; arrival bursts are undone; long gaps are resolved; temperature is checked.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <deque>
#include <memory>
#include <random>
#include <vector>

#include "frame_builder.hpp"
#include "gyrocompass/hal/kvh_stream_source.hpp"

namespace gyrocompass::hal {
namespace {

using std::chrono::milliseconds;

constexpr double kTrueRateHz = 962.4;
constexpr double kOmega_rad_s = 0.1;  // a known rotation rate about x

/// A live channel replaying scripted chunks, each stamped with a synthetic host arrival time, so
/// that timing is tested without waiting for a real clock.
class StampedChannel final : public ByteChannel {
 public:
  struct Chunk {
    std::vector<std::uint8_t> bytes;
    std::int64_t host_time_ns = 0;
    ChannelStatus status = ChannelStatus::kData;
  };
  void push(Chunk chunk) { chunks_.push_back(std::move(chunk)); }
  ChannelRead read_some(std::span<std::uint8_t> buffer, milliseconds) noexcept override {
    if (chunks_.empty()) return {ChannelStatus::kEnd, 0};
    Chunk& chunk = chunks_.front();
    if (chunk.status != ChannelStatus::kData) {
      const ChannelStatus status = chunk.status;
      chunks_.pop_front();
      return {status, 0};
    }
    const std::size_t n = std::min(buffer.size(), chunk.bytes.size());
    std::copy_n(chunk.bytes.begin(), n, buffer.begin());
    const ChannelRead got{ChannelStatus::kData, n, chunk.host_time_ns};
    chunk.bytes.erase(chunk.bytes.begin(), chunk.bytes.begin() + static_cast<std::ptrdiff_t>(n));
    if (chunk.bytes.empty()) chunks_.pop_front();
    return got;
  }
  std::string last_error() const override { return "unplugged"; }
  std::string describe() const override { return "stamped"; }

 private:
  std::deque<Chunk> chunks_;
};

/// Frame k of a device rotating at kOmega about x: delta angle = omega / true rate.
KvhFrame rotating_frame(std::int64_t k, double true_rate_hz = kTrueRateHz) {
  KvhFrame frame = test::make_frame(static_cast<std::uint8_t>(k % 128));
  frame.gyro = {static_cast<float>(kOmega_rad_s / true_rate_hz), 0.0f, 0.0f};
  return frame;
}

/// Feeds `seconds` of a 962.4 Hz device through a 16 ms USB latency timer with 1 ms jitter.
void feed_usb_bursts(StampedChannel& channel, std::int64_t first_frame, double seconds,
                     std::int64_t t0_ns, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> jitter_ns(0.0, 1e6);
  const auto frames = static_cast<std::int64_t>(seconds * kTrueRateHz);
  StampedChannel::Chunk chunk;
  double burst_end_s = 0.016;
  for (std::int64_t i = 0; i < frames; ++i) {
    const double sent_s = static_cast<double>(i) / kTrueRateHz;
    if (sent_s >= burst_end_s) {
      chunk.host_time_ns = t0_ns + std::llround(burst_end_s * 1e9 + jitter_ns(rng));
      channel.push(std::move(chunk));
      chunk = {};
      burst_end_s += 0.016;
    }
    test::append(chunk.bytes, rotating_frame(first_frame + i));
  }
  chunk.host_time_ns = t0_ns + std::llround(burst_end_s * 1e9);
  channel.push(std::move(chunk));
}

std::vector<ImuSample> read_all(ImuSource& source) {
  std::vector<ImuSample> samples;
  ImuSample sample;
  for (;;) {
    const ReadStatus status = source.read(sample, milliseconds(10));
    if (status == ReadStatus::kSample) {
      samples.push_back(sample);
    } else if (status == ReadStatus::kEndOfStream) {
      break;
    }
  }
  return samples;
}

TEST(KvhStreamTiming, A962HzDeviceDeclared1000GivesTheTrueRateAndRotation) {
  // GIVEN a 962.4 Hz device declared as 1000 Hz, 8 s behind a USB adapter
  auto channel = std::make_unique<StampedChannel>();
  std::mt19937_64 rng(11);
  feed_usb_bursts(*channel, 0, 8.0, 1'000'000'000'000, rng);
  KvhStreamSource source(std::move(channel), KvhDecoderConfig{}, KvhStreamOptions{});
  // WHEN decoded
  const auto samples = read_all(source);
  ASSERT_GT(samples.size(), 7600u);
  const auto health = source.health();
  // THEN the measured rate is reported within 0.1 % (and used)
  EXPECT_NEAR(health.measured_rate_hz, kTrueRateHz, kTrueRateHz * 1e-3);
  EXPECT_NEAR(health.rate_used_hz, kTrueRateHz, kTrueRateHz * 1e-3);
  EXPECT_FALSE(health.rate_implausible);
  // AND delta -> rate uses it: the known 0.1 rad/s is recovered within 0.1 % (the nominal
  // rate would give 3.9 % too much)
  const ImuSample& last = samples.back();
  EXPECT_NEAR(last.gyro_rad_s[0], kOmega_rad_s, kOmega_rad_s * 1e-3);
  // AND once measured, device time runs at the true rate (nominal would be 3.9 % short) and is
  // evenly spaced (no host jitter in it)
  const ImuSample& mid = samples[4000];
  EXPECT_NEAR(static_cast<double>(last.t_ns - mid.t_ns) * 1e-9,
              static_cast<double>(samples.size() - 1 - 4000) / kTrueRateHz, 1e-3);
  const auto& a = samples[samples.size() - 3];
  const auto& b = samples[samples.size() - 2];
  EXPECT_NEAR(static_cast<double>(last.t_ns - b.t_ns), static_cast<double>(b.t_ns - a.t_ns), 1.0);
  // AND the bursts were undone: the residual is the 1 ms jitter, not the 16 ms sawtooth
  EXPECT_LT(health.arrival_jitter_s, 1.5e-3);
}

TEST(KvhStreamTiming, ClockNominalKeepsTheDeclaredRate) {
  auto channel = std::make_unique<StampedChannel>();
  std::mt19937_64 rng(11);
  feed_usb_bursts(*channel, 0, 4.0, 1'000'000'000'000, rng);
  KvhStreamOptions options;
  options.measure_rate = false;
  KvhStreamSource source(std::move(channel), KvhDecoderConfig{}, options);
  const auto samples = read_all(source);
  const auto health = source.health();
  EXPECT_EQ(health.measured_rate_hz, 0.0);
  EXPECT_EQ(health.rate_used_hz, 1000.0);
  EXPECT_NEAR(samples.back().gyro_rad_s[0], kOmega_rad_s * 1000.0 / kTrueRateHz, 1e-6);
}

TEST(KvhStreamTiming, ADisconnectLongerThanTheCounterPeriodKeepsDeviceTime) {
  // GIVEN 4 s of stream, an unplug (kError), 2.5 s without data while the device kept running,
  // then the stream again (2406 frames lost: the 7-bit counter alone would see 2406 mod 128 = 102)
  auto channel = std::make_unique<StampedChannel>();
  std::mt19937_64 rng(5);
  const std::int64_t t0_ns = 1'000'000'000'000;
  feed_usb_bursts(*channel, 0, 4.0, t0_ns, rng);
  const auto first_frames = static_cast<std::int64_t>(4.0 * kTrueRateHz);
  channel->push({{}, 0, ChannelStatus::kError});
  const std::int64_t resume_frame = first_frames + 2406;
  feed_usb_bursts(*channel, resume_frame, 2.0,
                  t0_ns + std::llround(static_cast<double>(resume_frame) / kTrueRateHz * 1e9), rng);
  KvhStreamSource source(std::move(channel), KvhDecoderConfig{}, KvhStreamOptions{});
  std::vector<ImuSample> samples;
  ImuSample sample;
  int errors = 0;
  for (;;) {
    const ReadStatus status = source.read(sample, milliseconds(10));
    if (status == ReadStatus::kSample) samples.push_back(sample);
    if (status == ReadStatus::kError) ++errors;
    if (status == ReadStatus::kEndOfStream) break;
  }
  // THEN the samples after the gap sit 2407 true periods after the last one before it
  EXPECT_EQ(errors, 1);
  ASSERT_EQ(samples.size(), static_cast<std::size_t>(first_frames + 2.0 * kTrueRateHz));
  const ImuSample& before = samples[static_cast<std::size_t>(first_frames - 1)];
  const ImuSample& resumed = samples[static_cast<std::size_t>(first_frames)];
  EXPECT_NEAR(static_cast<double>(resumed.t_ns - before.t_ns) * 1e-9,
              static_cast<double>(resume_frame - (first_frames - 1)) / kTrueRateHz,
              0.5 / kTrueRateHz);
  const auto health = source.health();
  EXPECT_EQ(health.sequence_gaps, 2406u);
  EXPECT_EQ(health.sequence_gap_events, 1u);
  EXPECT_EQ(health.io_errors, 1u);
  EXPECT_NEAR(health.measured_rate_hz, kTrueRateHz, kTrueRateHz * 1e-4);
}

/// Frames [first, first + count) of a 1000 Hz device, each read the moment it arrives.
void feed_on_time(StampedChannel& channel, std::int64_t first, std::int64_t count,
                  std::int64_t t0_ns) {
  for (std::int64_t k = first; k < first + count; ++k) {
    StampedChannel::Chunk chunk;
    test::append(chunk.bytes, rotating_frame(k, 1000.0));
    chunk.host_time_ns = t0_ns + k * 1'000'000;
    channel.push(std::move(chunk));
  }
}

TEST(KvhStreamTiming, ABacklogReadLateIsNotMistakenForLostFrames) {
  // GIVEN 3 s of a 1000 Hz device read on time, then a reader that fell 200 ms behind: frames
  // 3000-3199 were waiting in the driver and come out in two reads, both at 3.2 s; then on time
  // again. Once straight after data, once after a read that timed out (a reader woken late
  // from its wait looks the same: it waited, then found a backlog).
  for (const bool after_timeout : {false, true}) {
    SCOPED_TRACE(after_timeout ? "after a timeout" : "straight after data");
    auto channel = std::make_unique<StampedChannel>();
    const std::int64_t t0_ns = 1'000'000'000'000;
    feed_on_time(*channel, 0, 3000, t0_ns);
    if (after_timeout) channel->push({{}, 0, ChannelStatus::kTimeout});
    for (std::int64_t first : {3000, 3100}) {
      StampedChannel::Chunk chunk;
      for (std::int64_t k = first; k < first + 100; ++k) {
        test::append(chunk.bytes, rotating_frame(k, 1000.0));
      }
      chunk.host_time_ns = t0_ns + std::int64_t{3200} * 1'000'000;
      channel->push(std::move(chunk));
    }
    feed_on_time(*channel, 3200, 1000, t0_ns);
    KvhStreamSource source(std::move(channel), KvhDecoderConfig{}, KvhStreamOptions{});
    const std::vector<ImuSample> samples = read_all(source);
    // THEN no frame is counted lost (the late arrivals look like a 102-frame gap, which would
    // have added a whole counter period of 128 lost frames), and device time runs evenly
    ASSERT_EQ(samples.size(), 4200u);
    EXPECT_EQ(source.health().sequence_gaps, 0u);
    EXPECT_EQ(source.health().sequence_gap_events, 0u);
    for (std::size_t i = 1; i < samples.size(); ++i) {
      ASSERT_NEAR(static_cast<double>(samples[i].t_ns - samples[i - 1].t_ns), 1e6, 1e3) << i;
    }
  }
}

TEST(KvhStreamTiming, AQuietLineLongerThanTheCounterPeriodIsRecoveredFromArrivalTimes) {
  // GIVEN 3 s read on time, then the line goes quiet (reads time out) while the device loses
  // 300 frames (2 whole counter periods + 44), then the stream again, read on time
  auto channel = std::make_unique<StampedChannel>();
  const std::int64_t t0_ns = 1'000'000'000'000;
  feed_on_time(*channel, 0, 3000, t0_ns);
  for (int i = 0; i < 3; ++i) channel->push({{}, 0, ChannelStatus::kTimeout});
  feed_on_time(*channel, 3300, 1000, t0_ns);
  KvhStreamSource source(std::move(channel), KvhDecoderConfig{}, KvhStreamOptions{});
  std::vector<ImuSample> samples;
  ImuSample sample;
  int timeouts = 0;
  for (;;) {
    const ReadStatus status = source.read(sample, milliseconds(10));
    if (status == ReadStatus::kSample) samples.push_back(sample);
    if (status == ReadStatus::kTimeout) ++timeouts;
    if (status == ReadStatus::kEndOfStream) break;
  }
  // THEN the 300 lost frames are counted, not 300 mod 128 = 44, and device time skips 301 periods
  EXPECT_EQ(timeouts, 3);
  ASSERT_EQ(samples.size(), 4000u);
  EXPECT_EQ(source.health().sequence_gaps, 300u);
  EXPECT_EQ(source.health().sequence_gap_events, 1u);
  EXPECT_NEAR(static_cast<double>(samples[3000].t_ns - samples[2999].t_ns), 301e6, 1e4);
}

TEST(KvhStreamTiming, OverTemperatureIsCountedAgainstTheLimit) {
  auto channel = std::make_unique<StampedChannel>();
  StampedChannel::Chunk chunk;
  for (int i = 0; i < 5; ++i) {
    KvhFrame frame = test::make_frame(static_cast<std::uint8_t>(i));
    frame.temperature = static_cast<std::int16_t>(i < 3 ? 80 : 60);
    test::append(chunk.bytes, frame);
  }
  chunk.host_time_ns = 1;
  channel->push(std::move(chunk));
  KvhStreamOptions options;
  options.over_temperature_limit_c = 75.0;
  KvhStreamSource source(std::move(channel), KvhDecoderConfig{}, options);
  ImuSample sample;
  for (int i = 0; i < 3; ++i) ASSERT_EQ(source.read(sample, milliseconds(10)), ReadStatus::kSample);
  auto health = source.health();
  EXPECT_EQ(health.over_temperature_frames, 3u);
  EXPECT_TRUE(health.over_temperature);
  EXPECT_EQ(health.temperature_c, 80.0);
  EXPECT_EQ(health.over_temperature_limit_c, 75.0);
  for (int i = 0; i < 2; ++i) ASSERT_EQ(source.read(sample, milliseconds(10)), ReadStatus::kSample);
  health = source.health();
  EXPECT_EQ(health.over_temperature_frames, 3u);
  EXPECT_FALSE(health.over_temperature);
  EXPECT_EQ(health.temperature_c, 60.0);
}

TEST(KvhStreamTiming, BadOverTemperatureLimitIsRejected) {
  KvhStreamOptions options;
  options.over_temperature_limit_c = 500.0;
  try {
    KvhStreamSource source(std::make_unique<StampedChannel>(), KvhDecoderConfig{}, options);
    FAIL() << "no error";
  } catch (const SourceError& e) {
    EXPECT_STREQ(e.what(),
                 "KvhStreamSource: over-temperature limit 500 degC outside [-100, 200] degC");
  }
}

TEST(KvhStreamTiming, FilesAreNotTimedByArrival) {
  // A non-live channel (no host time): the declared rate stays, nothing measured.
  auto channel = std::make_unique<StampedChannel>();
  StampedChannel::Chunk chunk;
  chunk.bytes = test::make_stream(3000);
  channel->push(std::move(chunk));  // host_time_ns = 0: not live
  KvhStreamSource source(std::move(channel), KvhDecoderConfig{}, KvhStreamOptions{});
  const auto samples = read_all(source);
  EXPECT_EQ(samples.size(), 3000u);
  const auto health = source.health();
  EXPECT_EQ(health.measured_rate_hz, 0.0);
  EXPECT_EQ(health.rate_used_hz, 1000.0);
  EXPECT_EQ(health.device_state, DeviceState::kNotApplicable);
  EXPECT_EQ(samples.back().t_ns, 2999 * 1'000'000LL);
}

}  // namespace
}  // namespace gyrocompass::hal
