// Differential test of the decode-path rewrite: the current KvhDecoder against the decoder of
// d0ce420 (legacy_kvh_decoder.hpp) on random, corrupted and re-chunked byte streams, with rate
// changes and gap hints. Same samples (bit for bit), same counters, after every chunk.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "frame_builder.hpp"
#include "gyrocompass/hal/kvh_decoder.hpp"
#include "legacy_kvh_decoder.hpp"

namespace gyrocompass::hal {
namespace {

void expect_same_counters(const SourceHealth& now, const SourceHealth& then, int trial) {
  ASSERT_EQ(now.frames_ok, then.frames_ok) << "trial " << trial;
  ASSERT_EQ(now.crc_errors, then.crc_errors) << "trial " << trial;
  ASSERT_EQ(now.resyncs, then.resyncs) << "trial " << trial;
  ASSERT_EQ(now.bytes_discarded, then.bytes_discarded) << "trial " << trial;
  ASSERT_EQ(now.truncated_bytes, then.truncated_bytes) << "trial " << trial;
  ASSERT_EQ(now.sequence_gaps, then.sequence_gaps) << "trial " << trial;
  ASSERT_EQ(now.sequence_gap_events, then.sequence_gap_events) << "trial " << trial;
  ASSERT_EQ(now.axis_invalid, then.axis_invalid) << "trial " << trial;
}

void expect_same_sample(const ImuSample& now, const ImuSample& then, int trial, std::size_t k) {
  ASSERT_EQ(now.t_ns, then.t_ns) << "trial " << trial << " sample " << k;
  ASSERT_EQ(now.sequence, then.sequence) << "trial " << trial << " sample " << k;
  ASSERT_EQ(now.status, then.status) << "trial " << trial << " sample " << k;
  // Bit-identical doubles (NaN payloads included) through their representation.
  for (std::size_t axis = 0; axis < 3; ++axis) {
    ASSERT_EQ(std::bit_cast<std::uint64_t>(now.gyro_rad_s[axis]),
              std::bit_cast<std::uint64_t>(then.gyro_rad_s[axis]))
        << "trial " << trial << " sample " << k;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(now.accel_m_s2[axis]),
              std::bit_cast<std::uint64_t>(then.accel_m_s2[axis]))
        << "trial " << trial << " sample " << k;
  }
  ASSERT_EQ(std::bit_cast<std::uint64_t>(now.temperature_c),
            std::bit_cast<std::uint64_t>(then.temperature_c))
      << "trial " << trial << " sample " << k;
}

/// A stream of frames with random payloads, skipped/repeated sequence numbers, invalid status
/// bits, garbage (biased towards header bytes), flipped bits, cut frames and lone headers.
std::vector<std::uint8_t> corrupted_stream(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_real_distribution<float> value(-2.0f, 2.0f);
  std::vector<std::uint8_t> stream;
  int sequence = byte(rng) % 128;
  const int frames = 50 + byte(rng) * 2;
  for (int i = 0; i < frames; ++i) {
    const int event = byte(rng);
    KvhFrame frame;
    frame.gyro = {value(rng) * 1e-4f, value(rng) * 1e-4f, value(rng) * 1e-4f};
    frame.accel_g = {value(rng), value(rng), value(rng)};
    frame.status = event < 20 ? static_cast<std::uint8_t>(byte(rng) & 0x77) : kStatusAllValid;
    frame.sequence = static_cast<std::uint8_t>(sequence);
    frame.temperature = static_cast<std::int16_t>(byte(rng) * 256 + byte(rng) - 32768);
    auto bytes = encode_format_a(frame);
    if (event >= 20 && event < 40) {
      bytes[static_cast<std::size_t>(byte(rng)) % kFormatASize] ^=
          static_cast<std::uint8_t>(1 << (byte(rng) % 8));
    }
    std::size_t keep = kFormatASize;
    if (event >= 40 && event < 50) keep = static_cast<std::size_t>(byte(rng)) % kFormatASize;
    stream.insert(stream.end(), bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(keep));
    if (event >= 50 && event < 80) {
      const int noise = byte(rng) % 40;
      for (int n = 0; n < noise; ++n) {
        const int b = byte(rng);
        stream.push_back(static_cast<std::uint8_t>(b < 48    ? 0xFE
                                                   : b < 80  ? 0x81
                                                   : b < 96  ? 0xFF
                                                   : b < 112 ? 0x55
                                                             : b));
      }
    }
    if (event >= 80 && event < 88) {
      stream.insert(stream.end(), kFormatAHeader.begin(), kFormatAHeader.end());
    }
    // next sequence: mostly +1, sometimes a gap, a repeat or a jump
    sequence = event < 200 ? sequence + 1 : event < 230 ? sequence + 1 + byte(rng) % 5 : byte(rng);
    sequence %= 128;
  }
  return stream;
}

TEST(KvhDecoderDifferential, SameSamplesAndCountersAsTheLegacyDecoderOnCorruptedStreams) {
  std::mt19937_64 rng(20261218);
  std::uniform_int_distribution<int> byte(0, 255);
  std::size_t total_samples = 0;
  std::uint64_t total_crc_errors = 0;
  for (int trial = 0; trial < 300; ++trial) {
    // GIVEN a random configuration and a random corrupted stream
    KvhDecoderConfig config;
    config.rate_hz = 1.0 + static_cast<double>(byte(rng)) * 39.0;
    config.rotation = byte(rng) % 2 == 0 ? RotationFormat::kDelta : RotationFormat::kRate;
    config.rotation_units = byte(rng) % 2 == 0 ? RotationUnits::kRad : RotationUnits::kDeg;
    config.temperature_units = static_cast<TemperatureUnits>(byte(rng) % 4);
    const auto stream = corrupted_stream(rng);
    KvhDecoder now(config);
    test::LegacyKvhDecoder then(config);

    // WHEN both get the same chunks (sizes 1..200, through feed() or write_area()/commit()),
    // rate changes and gap hints, draining one by one (legacy) and in batches (current)
    std::size_t offset = 0;
    std::vector<ImuSample> batch(1 + static_cast<std::size_t>(byte(rng)) % 16);
    std::size_t k = 0;
    while (offset < stream.size()) {
      const std::size_t chunk = std::min<std::size_t>(
          1 + static_cast<std::size_t>(byte(rng) * 200 / 256), stream.size() - offset);
      const auto piece = std::span(stream).subspan(offset, chunk);
      if (byte(rng) % 2 == 0) {
        ASSERT_EQ(now.feed(piece), chunk);
      } else {
        auto area = now.write_area();
        ASSERT_GE(area.size(), chunk);
        std::copy(piece.begin(), piece.end(), area.begin());
        now.commit(chunk);
      }
      ASSERT_EQ(then.feed(piece), chunk);
      offset += chunk;
      const int action = byte(rng);
      if (action < 8) {
        const double rate = 500.0 + static_cast<double>(byte(rng)) * 10.0;
        now.set_rate_hz(rate);
        then.set_rate_hz(rate);
      } else if (action < 16) {
        const double frames = static_cast<double>(byte(rng) * 20) - 100.0;
        now.hint_frames_elapsed(frames);
        then.hint_frames_elapsed(frames);
      }
      for (;;) {
        const std::size_t got = now.next_batch(batch);
        for (std::size_t i = 0; i < got; ++i, ++k) {
          ImuSample expected;
          ASSERT_TRUE(then.next(expected)) << "trial " << trial << " sample " << k;
          expect_same_sample(batch[i], expected, trial, k);
        }
        if (got < batch.size()) break;
      }
      ImuSample extra;
      ASSERT_FALSE(then.next(extra)) << "trial " << trial << ": legacy decoded more";
      ASSERT_EQ(now.buffered_bytes(), then.buffered_bytes()) << "trial " << trial;
      ASSERT_EQ(now.frame_index(), then.frame_index()) << "trial " << trial;
      expect_same_counters(now.counters(), then.counters(), trial);
    }
    now.finish();
    then.finish();
    // THEN the same frames came out and every counter agrees
    expect_same_counters(now.counters(), then.counters(), trial);
    total_samples += k;
    total_crc_errors += now.counters().crc_errors;
  }
  // The streams exercise both paths: many frames and many broken ones.
  EXPECT_GT(total_samples, 20000u);
  EXPECT_GT(total_crc_errors, 1000u);
}

TEST(KvhDecoderDifferential, VendorPacketDecodesIdentically) {
  std::vector<std::uint8_t> stream(test::kVendorPacket.begin(), test::kVendorPacket.end());
  KvhDecoder now;
  test::LegacyKvhDecoder then;
  now.feed(stream);
  then.feed(stream);
  ImuSample a;
  ImuSample b;
  ASSERT_TRUE(now.next(a));
  ASSERT_TRUE(then.next(b));
  expect_same_sample(a, b, 0, 0);
  EXPECT_EQ(a.sequence, 61);
}

}  // namespace
}  // namespace gyrocompass::hal
