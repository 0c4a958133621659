#include "gyrocompass/hal/kvh_decoder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "frame_builder.hpp"

namespace gyrocompass::hal {
namespace {

using test::append;
using test::make_frame;
using test::make_stream;

constexpr double kG0 = 9.80665;  // standard gravity: the definition of the unit g

/// Feeds `bytes` in chunks of `chunk` bytes, draining after every chunk, then finish().
std::vector<ImuSample> decode_all(KvhDecoder& decoder, std::span<const std::uint8_t> bytes,
                                  std::size_t chunk = 64 * 1024) {
  std::vector<ImuSample> samples;
  ImuSample sample;
  std::size_t offset = 0;
  while (offset < bytes.size()) {
    const std::size_t size = std::min(chunk, bytes.size() - offset);
    const std::size_t taken = decoder.feed(bytes.subspan(offset, size));
    EXPECT_GT(taken, 0u);
    offset += taken;
    while (decoder.next(sample)) samples.push_back(sample);
  }
  decoder.finish();
  return samples;
}

std::vector<ImuSample> decode_all(std::span<const std::uint8_t> bytes,
                                  KvhDecoderConfig config = {}) {
  KvhDecoder decoder(config);
  return decode_all(decoder, bytes);
}

TEST(KvhDecoder, VendorPacketBecomesRatesAndMetresPerSecondSquared) {
  // GIVEN the vendor packet in the default delta format at 1000 Hz
  KvhDecoder decoder;
  ASSERT_EQ(decoder.feed(test::kVendorPacket), kFormatASize);
  ImuSample sample;
  // WHEN decoded
  ASSERT_TRUE(decoder.next(sample));
  // THEN rate = delta * 1000 Hz, accel = g * g0, first sample at t = 0
  EXPECT_EQ(sample.t_ns, 0);
  EXPECT_NEAR(sample.gyro_rad_s[0], 2.019593e-5 * 1000.0, 5e-9);
  EXPECT_NEAR(sample.gyro_rad_s[1], 5.159911e-5 * 1000.0, 5e-9);
  EXPECT_NEAR(sample.gyro_rad_s[2], -1.311125e-5 * 1000.0, 5e-9);
  EXPECT_NEAR(sample.accel_m_s2[0], -1.001906 * kG0, 5e-6);
  EXPECT_NEAR(sample.accel_m_s2[1], -0.003495 * kG0, 5e-6);
  EXPECT_NEAR(sample.accel_m_s2[2], 0.002109 * kG0, 5e-6);
  EXPECT_EQ(sample.temperature_c, 40.0);
  EXPECT_EQ(sample.status, 0x77);
  EXPECT_EQ(sample.sequence, 61);
  EXPECT_TRUE(sample.all_valid());
  EXPECT_FALSE(decoder.next(sample));
  EXPECT_EQ(decoder.counters().frames_ok, 1u);
  EXPECT_EQ(decoder.counters().resyncs, 0u);
  EXPECT_EQ(decoder.counters().bytes_discarded, 0u);
}

TEST(KvhDecoder, DeltaToRateScalesWithTheDataRate) {
  // GIVEN delta angles of 1e-3 rad at 500 Hz THEN 0.5 rad/s and 2 ms between samples
  std::vector<std::uint8_t> stream;
  KvhFrame frame = make_frame(0);
  frame.gyro = {1e-3f, -2e-3f, 0.0f};
  append(stream, frame);
  frame.sequence = 1;
  append(stream, frame);
  const auto samples = decode_all(stream, {500.0, RotationFormat::kDelta});
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_NEAR(samples[1].gyro_rad_s[0], 0.5, 1e-7);
  EXPECT_NEAR(samples[1].gyro_rad_s[1], -1.0, 1e-7);
  EXPECT_EQ(samples[1].gyro_rad_s[2], 0.0);
  EXPECT_EQ(samples[1].t_ns, 2'000'000);

  const auto at_1000 = decode_all(stream, {1000.0, RotationFormat::kDelta});
  EXPECT_NEAR(at_1000[1].gyro_rad_s[0], 1.0, 1e-7);
  EXPECT_EQ(at_1000[1].t_ns, 1'000'000);
}

TEST(KvhDecoder, RateFormatPassesGyroThrough) {
  std::vector<std::uint8_t> stream;
  KvhFrame frame = make_frame(0);
  frame.gyro = {0.25f, -0.5f, 1.0f};
  append(stream, frame);
  const auto samples = decode_all(stream, {250.0, RotationFormat::kRate});
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0].gyro_rad_s[0], 0.25);
  EXPECT_EQ(samples[0].gyro_rad_s[1], -0.5);
  EXPECT_EQ(samples[0].gyro_rad_s[2], 1.0);
}

TEST(KvhDecoder, TimeLineFollowsTheNominalRateRounded) {
  // GIVEN 962.4 Hz (non-integral period) THEN t_ns = round(k * 1e9 / 962.4)
  const auto stream = make_stream(300);
  const auto samples = decode_all(stream, {962.4, RotationFormat::kDelta});
  ASSERT_EQ(samples.size(), 300u);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    ASSERT_EQ(samples[k].t_ns, std::llround(static_cast<double>(k) * 1e9 / 962.4)) << k;
  }
}

TEST(KvhDecoder, BadCrcIsCountedAndTheNextGoodFrameDecoded) {
  // GIVEN frames 0, 1 (one payload bit flipped), 2
  std::vector<std::uint8_t> stream = make_stream(3);
  stream[36 + 10] ^= 0x04;
  KvhDecoder decoder;
  const auto samples = decode_all(decoder, stream);
  // THEN frames 0 and 2 come out, the broken one costs 36 bytes and one resync
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_EQ(samples[0].sequence, 0);
  EXPECT_EQ(samples[1].sequence, 2);
  EXPECT_EQ(samples[1].t_ns, 2'000'000);  // the lost frame still takes its time slot
  const auto& c = decoder.counters();
  EXPECT_EQ(c.frames_ok, 2u);
  EXPECT_EQ(c.crc_errors, 1u);
  EXPECT_EQ(c.resyncs, 1u);
  EXPECT_EQ(c.bytes_discarded, 36u);
  EXPECT_EQ(c.sequence_gaps, 1u);
  EXPECT_EQ(c.truncated_bytes, 0u);
}

TEST(KvhDecoder, GoodFrameStartingInsideABrokenOneIsKept) {
  // GIVEN the first 20 bytes of a frame (cut off) immediately followed by a whole frame
  const auto whole = make_stream(2);
  std::vector<std::uint8_t> stream(whole.begin(), whole.begin() + 20);
  stream.insert(stream.end(), whole.begin() + 36, whole.end());
  KvhDecoder decoder;
  const auto samples = decode_all(decoder, stream);
  // THEN the 36-byte window from the cut frame fails its CRC, and the frame inside it is found
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0].sequence, 1);
  EXPECT_EQ(decoder.counters().crc_errors, 1u);
  EXPECT_EQ(decoder.counters().bytes_discarded, 20u);
  EXPECT_EQ(decoder.counters().resyncs, 1u);
}

TEST(KvhDecoder, GarbageBeforeAndBetweenFramesIsSkippedExactly) {
  // GIVEN 10 garbage bytes, 2 frames, 7 garbage bytes, 2 frames (garbage without 0xFE)
  std::vector<std::uint8_t> stream(10, 0x11);
  append(stream, make_stream(2, 0));
  append(stream, std::vector<std::uint8_t>{0x00, 0xFF, 0x55, 0x81, 0x7F, 0x01, 0x02});
  append(stream, make_stream(2, 2));
  KvhDecoder decoder;
  const auto samples = decode_all(decoder, stream);
  ASSERT_EQ(samples.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(samples[k].sequence, k);
  EXPECT_EQ(decoder.counters().bytes_discarded, 17u);
  EXPECT_EQ(decoder.counters().resyncs, 2u);
  EXPECT_EQ(decoder.counters().crc_errors, 0u);
  EXPECT_EQ(decoder.counters().sequence_gaps, 0u);
}

TEST(KvhDecoder, HeaderPatternInsideGarbageCostsOneCrcErrorAndNoFrame) {
  // GIVEN garbage holding a fake header, then a good frame
  std::vector<std::uint8_t> stream{0x01, 0xFE, 0x81, 0xFF, 0x55, 0x10, 0x20, 0x30, 0x40, 0xFE,
                                   0x81, 0x33, 0x44, 0x55, 0x66, 0x77, 0x88, 0x99, 0xAA, 0xBB};
  const std::size_t garbage = stream.size();
  append(stream, make_frame(9));
  KvhDecoder decoder;
  const auto samples = decode_all(decoder, stream);
  // THEN the fake header fails its CRC, the partial "FE 81" is skipped, the frame survives
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0].sequence, 9);
  EXPECT_EQ(decoder.counters().crc_errors, 1u);
  EXPECT_EQ(decoder.counters().bytes_discarded, garbage);
  EXPECT_EQ(decoder.counters().resyncs, 1u);
}

TEST(KvhDecoder, TruncatedEndIsCountedAtFinish) {
  std::vector<std::uint8_t> stream = make_stream(3);
  stream.resize(2 * 36 + 20);
  KvhDecoder decoder;
  const auto samples = decode_all(decoder, stream);
  EXPECT_EQ(samples.size(), 2u);
  EXPECT_EQ(decoder.counters().truncated_bytes, 20u);
  EXPECT_EQ(decoder.counters().bytes_discarded, 0u);
}

TEST(KvhDecoder, PartialHeaderAtTheEndIsTruncatedNotDiscarded) {
  std::vector<std::uint8_t> stream = make_stream(1);
  append(stream, std::vector<std::uint8_t>{0x42, 0xFE, 0x81, 0xFF});
  KvhDecoder decoder;
  const auto samples = decode_all(decoder, stream);
  EXPECT_EQ(samples.size(), 1u);
  EXPECT_EQ(decoder.counters().bytes_discarded, 1u);
  EXPECT_EQ(decoder.counters().truncated_bytes, 3u);
}

TEST(KvhDecoder, SequenceWrapIsNotAGap) {
  const auto stream = make_stream(6, 125);  // 125 126 127 0 1 2
  KvhDecoder decoder;
  const auto samples = decode_all(decoder, stream);
  ASSERT_EQ(samples.size(), 6u);
  EXPECT_EQ(samples[3].sequence, 0);
  for (std::size_t k = 0; k < 6; ++k)
    EXPECT_EQ(samples[k].t_ns, static_cast<std::int64_t>(k) * 1'000'000);
  EXPECT_EQ(decoder.counters().sequence_gaps, 0u);
}

TEST(KvhDecoder, GapsAcrossTheWrapAdvanceTime) {
  // GIVEN sequences 120, 126, 1 (missing 121-125 and 127, 0) at 1000 Hz
  std::vector<std::uint8_t> stream;
  append(stream, make_frame(120));
  append(stream, make_frame(126));
  append(stream, make_frame(1));
  KvhDecoder decoder;
  const auto samples = decode_all(decoder, stream);
  ASSERT_EQ(samples.size(), 3u);
  EXPECT_EQ(samples[0].t_ns, 0);
  EXPECT_EQ(samples[1].t_ns, 6'000'000);
  EXPECT_EQ(samples[2].t_ns, 9'000'000);
  EXPECT_EQ(decoder.counters().sequence_gaps, 5u + 2u);
}

TEST(KvhDecoder, RepeatedSequenceCountsAsAFullWrap) {
  // (seq - last - 1) mod 128 = 127 for a repeat: the counter cannot tell a repeat from 127 lost
  // frames; the gap counter makes the anomaly visible.
  std::vector<std::uint8_t> stream;
  append(stream, make_frame(5));
  append(stream, make_frame(5));
  KvhDecoder decoder;
  const auto samples = decode_all(decoder, stream);
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_EQ(decoder.counters().sequence_gaps, 127u);
  EXPECT_EQ(samples[1].t_ns, 128'000'000);
}

TEST(KvhDecoder, StatusBitsAreCountedPerAxis) {
  std::vector<std::uint8_t> stream;
  append(stream, make_frame(0, 0x77));
  append(stream, make_frame(1, 0x77 & ~0x02));  // gyro Y invalid
  append(stream, make_frame(2, 0x77 & ~0x40));  // accel Z invalid
  append(stream, make_frame(3, 0x00));          // all invalid
  append(stream, make_frame(4, 0x77 & ~0x11));  // gyro X and accel X invalid
  KvhDecoder decoder;
  const auto samples = decode_all(decoder, stream);
  ASSERT_EQ(samples.size(), 5u);
  EXPECT_TRUE(samples[0].all_valid());
  EXPECT_FALSE(samples[1].all_valid());
  EXPECT_EQ(samples[3].status, 0x00);
  const std::array<std::uint64_t, 6> expected{2, 2, 1, 2, 1, 2};  // gx gy gz ax ay az
  EXPECT_EQ(decoder.counters().axis_invalid, expected);
}

TEST(KvhDecoder, AnyChunkingGivesTheSameSamplesAndCounters) {
  // GIVEN a stream with garbage, a broken frame, a wrap, a gap and a truncated end
  std::vector<std::uint8_t> stream{0x01, 0x02, 0xFE, 0x81, 0x03};
  append(stream, make_stream(40, 100));
  append(stream, std::vector<std::uint8_t>{0xFE, 0x81, 0xFF, 0x55, 0x00});
  auto broken = make_stream(1, 12);
  broken[20] ^= 0x80;
  append(stream, broken);
  append(stream, make_stream(30, 13));
  const auto tail = make_stream(1, 43);
  stream.insert(stream.end(), tail.begin(), tail.begin() + 17);

  KvhDecoder reference_decoder;
  const auto reference = decode_all(reference_decoder, stream);
  ASSERT_EQ(reference.size(), 70u);
  EXPECT_EQ(reference_decoder.counters().crc_errors, 2u);
  EXPECT_EQ(reference_decoder.counters().bytes_discarded, 5u + 5u + 36u);
  EXPECT_EQ(reference_decoder.counters().resyncs, 2u);
  EXPECT_EQ(reference_decoder.counters().truncated_bytes, 17u);
  EXPECT_EQ(reference_decoder.counters().sequence_gaps, 1u);  // seq 12 lost

  // WHEN fed in chunks of 1..37 bytes THEN identical output and counters
  for (std::size_t chunk = 1; chunk <= 37; ++chunk) {
    KvhDecoder decoder;
    const auto samples = decode_all(decoder, stream, chunk);
    ASSERT_EQ(samples.size(), reference.size()) << "chunk " << chunk;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      ASSERT_EQ(samples[k].t_ns, reference[k].t_ns) << "chunk " << chunk << " sample " << k;
      ASSERT_EQ(samples[k].sequence, reference[k].sequence);
      ASSERT_EQ(samples[k].gyro_rad_s, reference[k].gyro_rad_s);
      ASSERT_EQ(samples[k].accel_m_s2, reference[k].accel_m_s2);
    }
    const auto& c = decoder.counters();
    const auto& r = reference_decoder.counters();
    EXPECT_EQ(c.frames_ok, r.frames_ok) << "chunk " << chunk;
    EXPECT_EQ(c.crc_errors, r.crc_errors) << "chunk " << chunk;
    EXPECT_EQ(c.resyncs, r.resyncs) << "chunk " << chunk;
    EXPECT_EQ(c.bytes_discarded, r.bytes_discarded) << "chunk " << chunk;
    EXPECT_EQ(c.sequence_gaps, r.sequence_gaps) << "chunk " << chunk;
    EXPECT_EQ(c.truncated_bytes, r.truncated_bytes) << "chunk " << chunk;
  }
}

TEST(KvhDecoder, WriteAreaAndCommitWorkLikeFeed) {
  const auto stream = make_stream(5);
  KvhDecoder decoder;
  std::size_t offset = 0;
  std::size_t decoded = 0;
  ImuSample sample;
  while (offset < stream.size()) {
    auto area = decoder.write_area();
    const std::size_t n = std::min<std::size_t>({area.size(), 13, stream.size() - offset});
    std::copy_n(stream.begin() + static_cast<std::ptrdiff_t>(offset), n, area.begin());
    decoder.commit(n);
    offset += n;
    while (decoder.next(sample)) ++decoded;
  }
  EXPECT_EQ(decoded, 5u);
}

TEST(KvhDecoder, EveryByteIsAccountedForInRandomNoise) {
  // GIVEN random bytes with frames sprinkled in (fixed seed)
  std::mt19937_64 rng(42);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<std::uint8_t> stream;
  int frames_inserted = 0;
  for (int block = 0; block < 500; ++block) {
    const int noise = byte(rng) % 50;
    for (int i = 0; i < noise; ++i) {
      // bias towards header bytes to exercise partial matches
      const int b = byte(rng);
      stream.push_back(static_cast<std::uint8_t>(b < 64 ? 0xFE : b < 96 ? 0x81 : b));
    }
    append(stream, make_frame(static_cast<std::uint8_t>(block % 128)));
    ++frames_inserted;
  }
  KvhDecoder decoder;
  const auto samples = decode_all(decoder, stream, 97);
  const auto& c = decoder.counters();
  // THEN every inserted frame is found (random noise does not forge a CRC) and the bytes add up
  EXPECT_EQ(samples.size(), static_cast<std::size_t>(frames_inserted));
  EXPECT_EQ(c.frames_ok * kFormatASize + c.bytes_discarded + c.truncated_bytes, stream.size());
}

TEST(KvhDecoder, BufferFullWithoutDrainingRefusesMoreBytes) {
  KvhDecoder decoder;
  const std::vector<std::uint8_t> junk(100 * 1024, 0x00);
  const std::size_t taken = decoder.feed(junk);
  EXPECT_EQ(taken, 64u * 1024u);
  EXPECT_TRUE(decoder.write_area().empty());
  ImuSample sample;
  EXPECT_FALSE(decoder.next(sample));  // discards the junk
  EXPECT_EQ(decoder.write_area().size(), 64u * 1024u);
  EXPECT_EQ(decoder.counters().bytes_discarded, 64u * 1024u);
}

}  // namespace
}  // namespace gyrocompass::hal
