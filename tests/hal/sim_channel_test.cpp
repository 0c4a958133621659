#include "gyrocompass/hal/sim/sim_channel.hpp"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <vector>

#include "gyrocompass/hal/kvh_decoder.hpp"
#include "gyrocompass/hal/kvh_format_a.hpp"
#include "gyrocompass/hal/sim/sim_frame_generator.hpp"

namespace gyrocompass::hal::sim {
namespace {

using std::chrono::milliseconds;

std::vector<std::uint8_t> drain(SimChannel& channel, std::size_t chunk) {
  std::vector<std::uint8_t> out;
  std::vector<std::uint8_t> buffer(chunk);
  for (;;) {
    const auto read = channel.read_some(buffer, milliseconds(0));
    if (read.status == ChannelStatus::kEnd) break;
    EXPECT_EQ(read.status, ChannelStatus::kData);
    EXPECT_LE(read.bytes, chunk);
    out.insert(out.end(), buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(read.bytes));
  }
  return out;
}

SimConfig short_run() {
  SimConfig config;
  config.duration_s = 0.3;  // 300 frames: the sequence wraps twice
  config.speed = PlaybackSpeed::max();
  return config;
}

TEST(SimChannel, EmitsValidFormatAFramesWithAWrappingSequence) {
  SimChannel channel(short_run());
  const auto bytes = drain(channel, 64 * 1024);
  ASSERT_EQ(bytes.size(), 300u * kFormatASize);
  for (std::size_t k = 0; k < 300; ++k) {
    const auto frame = parse_format_a(
        std::span<const std::uint8_t, kFormatASize>(bytes.data() + k * kFormatASize, kFormatASize));
    ASSERT_TRUE(frame.has_value()) << k;
    EXPECT_EQ(frame->sequence, k % 128);
    EXPECT_EQ(frame->status, 0x77);
    EXPECT_EQ(frame->temperature, 40);
  }
}

TEST(SimChannel, AnyBufferSizeGivesTheSameBytes) {
  SimChannel reference_channel(short_run());
  const auto reference = drain(reference_channel, 64 * 1024);
  for (std::size_t chunk = 1; chunk <= 37; ++chunk) {
    SimChannel channel(short_run());
    ASSERT_EQ(drain(channel, chunk), reference) << "chunk " << chunk;
  }
}

TEST(SimChannel, EmptyBufferIsATimeoutNotTheEnd) {
  SimChannel channel(short_run());
  EXPECT_EQ(channel.read_some({}, milliseconds(0)).status, ChannelStatus::kTimeout);
}

TEST(SimChannel, GeneratorDrawsTheSameFramesTheChannelSends) {
  SimFrameGenerator generator(short_run());
  SimChannel channel(short_run());
  const auto bytes = drain(channel, 1000);
  std::size_t k = 0;
  while (!generator.finished()) {
    const auto expected = encode_format_a(generator.next());
    ASSERT_TRUE(std::equal(expected.begin(), expected.end(),
                           bytes.begin() + static_cast<std::ptrdiff_t>(k * kFormatASize)));
    ++k;
  }
  EXPECT_EQ(k, 300u);
  EXPECT_EQ(generator.frame_limit(), 300u);
}

TEST(SimChannel, AMillionFramesDecode) {
  // Throughput is measured by the benchmark, not asserted here; this checks the volume path.
  SimConfig config;
  config.duration_s = 1000.0;  // 1 M frames at 1 kHz
  config.speed = PlaybackSpeed::max();
  SimChannel channel(config);
  KvhDecoder decoder;
  ImuSample sample;
  std::uint64_t samples = 0;
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    const auto read = channel.read_some(decoder.write_area(), milliseconds(0));
    if (read.status == ChannelStatus::kEnd) break;
    decoder.commit(read.bytes);
    while (decoder.next(sample)) ++samples;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RecordProperty("seconds_per_million_frames", std::to_string(seconds));
  EXPECT_EQ(samples, 1'000'000u);
  EXPECT_EQ(decoder.counters().frames_ok, 1'000'000u);
  EXPECT_EQ(decoder.counters().sequence_gaps, 0u);
  EXPECT_EQ(sample.t_ns, 999'999'000'000LL);
}

}  // namespace
}  // namespace gyrocompass::hal::sim
