#include "gyrocompass/hal/kvh_stream_source.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>

#include "frame_builder.hpp"
#include "gyrocompass/hal/file_channel.hpp"
#include "scripted_channel.hpp"
#include "temp_dir.hpp"

namespace gyrocompass::hal {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

using test::ScriptedChannel;  // scripted_channel.hpp: plays a fixed list of reads

std::unique_ptr<KvhStreamSource> file_source(const std::filesystem::path& path,
                                             KvhDecoderConfig config = {},
                                             PlaybackSpeed speed = PlaybackSpeed::max()) {
  return std::make_unique<KvhStreamSource>(std::make_unique<FileChannel>(path), config, speed);
}

TEST(KvhStreamSource, PlaysBackAFileThenEnds) {
  // GIVEN a capture of 300 frames (wrapping the sequence) plus 10 stray bytes
  test::TempDir dir;
  auto bytes = test::make_stream(300);
  bytes.insert(bytes.end(), 10, 0x00);
  test::write_file(dir / "run.kvh", bytes);
  auto source = file_source(dir / "run.kvh");
  // WHEN read to the end
  ImuSample sample;
  int count = 0;
  while (source->read(sample, milliseconds(100)) == ReadStatus::kSample) {
    const auto expected = test::make_frame(static_cast<std::uint8_t>(count % 128));
    ASSERT_EQ(sample.t_ns, count * 1'000'000LL);
    ASSERT_EQ(sample.sequence, expected.sequence);
    ASSERT_NEAR(sample.gyro_rad_s[2], static_cast<double>(expected.gyro[2]) * 1000.0, 1e-12);
    ASSERT_NEAR(sample.accel_m_s2[2], -9.80665, 1e-12);
    ++count;
  }
  // THEN all frames, then end of stream for good, counters as expected
  EXPECT_EQ(count, 300);
  EXPECT_EQ(source->read(sample, milliseconds(0)), ReadStatus::kEndOfStream);
  const auto health = source->health();
  EXPECT_EQ(health.frames_ok, 300u);
  EXPECT_EQ(health.bytes_discarded, 10u);
  EXPECT_EQ(health.io_errors, 0u);
  EXPECT_EQ(source->nominal_rate_hz(), 1000.0);
  EXPECT_EQ(source->describe(),
            "file '" + (dir / "run.kvh").string() + "' @ 1000 Hz, delta, speed max");
}

TEST(KvhStreamSource, RateAndRotationFormatAreApplied) {
  test::TempDir dir;
  std::vector<std::uint8_t> bytes;
  KvhFrame frame = test::make_frame(0);
  frame.gyro = {0.125f, 0.0f, 0.0f};
  test::append(bytes, frame);
  frame.sequence = 1;
  test::append(bytes, frame);
  test::write_file(dir / "rate.kvh", bytes);
  auto source = file_source(dir / "rate.kvh", {250.0, RotationFormat::kRate});
  ImuSample sample;
  ASSERT_EQ(source->read(sample, milliseconds(100)), ReadStatus::kSample);
  ASSERT_EQ(source->read(sample, milliseconds(100)), ReadStatus::kSample);
  EXPECT_EQ(sample.gyro_rad_s[0], 0.125);
  EXPECT_EQ(sample.t_ns, 4'000'000);
  EXPECT_EQ(source->nominal_rate_hz(), 250.0);
}

TEST(KvhStreamSource, RealtimePacingFollowsDeviceTime) {
  // GIVEN 41 frames at 1000 Hz (40 ms of device time) played in real time
  test::TempDir dir;
  test::write_file(dir / "rt.kvh", test::make_stream(41));
  auto source = file_source(dir / "rt.kvh", {}, PlaybackSpeed::realtime());
  ImuSample sample;
  const auto start = Clock::now();
  int count = 0;
  ReadStatus status;
  while ((status = source->read(sample, milliseconds(100))) != ReadStatus::kEndOfStream) {
    if (status == ReadStatus::kSample) ++count;
  }
  // THEN it takes at least 40 ms of wall time
  EXPECT_EQ(count, 41);
  EXPECT_GE(Clock::now() - start, milliseconds(40));
}

TEST(KvhStreamSource, ShortTimeoutGivesTimeoutWhileTheSampleIsNotDue) {
  test::TempDir dir;
  test::write_file(dir / "slow.kvh", test::make_stream(2));
  auto source = file_source(dir / "slow.kvh", {10.0, RotationFormat::kDelta},
                            PlaybackSpeed::realtime());  // 100 ms between samples
  ImuSample sample;
  ASSERT_EQ(source->read(sample, milliseconds(0)), ReadStatus::kSample);
  EXPECT_EQ(source->read(sample, milliseconds(5)), ReadStatus::kTimeout);
  EXPECT_EQ(source->read(sample, milliseconds(500)), ReadStatus::kSample);
  EXPECT_EQ(sample.sequence, 1);
  EXPECT_EQ(sample.t_ns, 100'000'000);
}

TEST(KvhStreamSource, ChannelTimeoutsAndErrorsBecomeStatuses) {
  const auto frames = test::make_stream(2);
  std::vector<std::uint8_t> first(frames.begin(), frames.begin() + 50);
  std::vector<std::uint8_t> second(frames.begin() + 50, frames.end());
  auto channel = std::make_unique<ScriptedChannel>(std::vector<ScriptedChannel::Step>{
      {ChannelStatus::kData, first},
      {ChannelStatus::kTimeout, {}},
      {ChannelStatus::kError, {}},
      {ChannelStatus::kData, second},
  });
  KvhStreamSource source(std::move(channel), {});
  ImuSample sample;
  EXPECT_EQ(source.read(sample, milliseconds(10)), ReadStatus::kSample);
  EXPECT_EQ(source.read(sample, milliseconds(10)), ReadStatus::kTimeout);
  EXPECT_EQ(source.read(sample, milliseconds(10)), ReadStatus::kError);
  EXPECT_EQ(source.health().io_errors, 1u);
  EXPECT_EQ(source.health().last_error, "scripted failure");
  EXPECT_EQ(source.read(sample, milliseconds(10)), ReadStatus::kSample);  // recovered
  EXPECT_EQ(sample.sequence, 1);
  EXPECT_EQ(source.read(sample, milliseconds::max()), ReadStatus::kEndOfStream);  // "forever"
}

TEST(KvhStreamSource, ConstructionFailsCleanly) {
  EXPECT_THROW(KvhStreamSource(nullptr, {}), SourceError);
  EXPECT_THROW(
      KvhStreamSource(std::make_unique<ScriptedChannel>(std::vector<ScriptedChannel::Step>{}),
                      {0.0, RotationFormat::kDelta}),
      SourceError);
  EXPECT_THROW(
      KvhStreamSource(std::make_unique<ScriptedChannel>(std::vector<ScriptedChannel::Step>{}),
                      {10001.0, RotationFormat::kDelta}),
      SourceError);
}

}  // namespace
}  // namespace gyrocompass::hal
