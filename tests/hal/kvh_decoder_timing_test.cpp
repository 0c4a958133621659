// The decoder's time line under a changing rate, gap hints and unit settings.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "frame_builder.hpp"
#include "gyrocompass/hal/kvh_decoder.hpp"

namespace gyrocompass::hal {
namespace {

ImuSample decode_one(KvhDecoder& decoder, const KvhFrame& frame) {
  const auto bytes = encode_format_a(frame);
  EXPECT_EQ(decoder.feed(bytes), kFormatASize);
  ImuSample sample;
  EXPECT_TRUE(decoder.next(sample));
  return sample;
}

TEST(KvhDecoderTiming, SetRateKeepsTheTimeLineContinuous) {
  // GIVEN 10 frames at the declared 1000 Hz
  KvhDecoder decoder;
  for (int i = 0; i < 10; ++i) decode_one(decoder, test::make_frame(static_cast<std::uint8_t>(i)));
  EXPECT_EQ(decoder.frame_index(), 9);
  // WHEN the rate becomes 962.4 Hz (measured)
  decoder.set_rate_hz(962.4);
  KvhFrame frame = test::make_frame(10);
  frame.gyro = {1e-4f, 0.0f, 0.0f};
  const ImuSample next = decode_one(decoder, frame);
  // THEN t_ns continues from 9 ms by one 962.4 Hz period, and delta -> rate uses 962.4 Hz
  EXPECT_EQ(next.t_ns, 9'000'000 + std::llround(1e9 / 962.4));
  EXPECT_NEAR(next.gyro_rad_s[0], static_cast<double>(1e-4f) * 962.4, 1e-15);
  EXPECT_EQ(decoder.config().rate_hz, 962.4);
  // AND 100 frames later it has advanced 100 periods (no rounding drift)
  for (int i = 11; i <= 110; ++i) {
    frame = test::make_frame(static_cast<std::uint8_t>(i % 128));
    const ImuSample s = decode_one(decoder, frame);
    if (i == 110) {
      EXPECT_EQ(s.t_ns, std::llround(9e6 + 101.0 * 1e9 / 962.4));
    }
  }
}

TEST(KvhDecoderTiming, HintAddsWholeCounterPeriods) {
  KvhDecoder decoder;
  decode_one(decoder, test::make_frame(0));
  // GIVEN host time says ~1000 frames elapsed but the counter says 5 (1000 = 7 * 128 + 104)
  // WHEN the next frame has sequence 6 (5 missing per the counter) and a hint of 1000 frames
  decoder.hint_frames_elapsed(1000.0);
  const ImuSample late = decode_one(decoder, test::make_frame(6));
  // THEN the hint adds round((1000 - 1 - 5) / 128) = 8 periods: 5 + 1024 missing
  EXPECT_EQ(decoder.counters().sequence_gaps, 5u + 1024u);
  EXPECT_EQ(decoder.counters().sequence_gap_events, 1u);
  EXPECT_EQ(late.t_ns, 1030 * 1'000'000LL);
  // AND a hint is used once: the next frame follows normally
  const ImuSample after = decode_one(decoder, test::make_frame(7));
  EXPECT_EQ(after.t_ns, 1031 * 1'000'000LL);
}

TEST(KvhDecoderTiming, HintsWithinHalfACounterPeriodChangeNothing) {
  KvhDecoder decoder;
  decode_one(decoder, test::make_frame(0));
  decoder.hint_frames_elapsed(40.0);  // jittery host: 40 frames, counter says 1 -> keep 1
  decode_one(decoder, test::make_frame(1));
  decoder.hint_frames_elapsed(-5.0);  // nonsense hints are ignored
  decode_one(decoder, test::make_frame(2));
  decoder.hint_frames_elapsed(std::nan(""));
  decode_one(decoder, test::make_frame(3));
  EXPECT_EQ(decoder.counters().sequence_gaps, 0u);
  EXPECT_EQ(decoder.frame_index(), 3);
}

TEST(KvhDecoderTiming, DegreesAndFahrenheitAreConverted) {
  KvhDecoderConfig config;
  config.rate_hz = 100.0;
  config.rotation = RotationFormat::kRate;
  config.rotation_units = RotationUnits::kDeg;
  config.temperature_units = TemperatureUnits::kFahrenheit;
  KvhDecoder decoder(config);
  KvhFrame frame = test::make_frame(0);
  frame.gyro = {90.0f, 0.0f, -180.0f};
  frame.temperature = 212;
  const ImuSample sample = decode_one(decoder, frame);
  EXPECT_NEAR(sample.gyro_rad_s[0], std::numbers::pi / 2.0, 1e-12);
  EXPECT_NEAR(sample.gyro_rad_s[2], -std::numbers::pi, 1e-12);
  EXPECT_NEAR(sample.temperature_c, 100.0, 1e-12);
}

TEST(KvhDecoderTiming, DeltaDegreesScaleByRate) {
  KvhDecoderConfig config;
  config.rotation_units = RotationUnits::kDeg;
  KvhDecoder decoder(config);  // delta at 1000 Hz
  KvhFrame frame = test::make_frame(0);
  frame.gyro = {0.001f, 0.0f, 0.0f};  // 0.001 deg per frame = 1 deg/s
  const ImuSample sample = decode_one(decoder, frame);
  EXPECT_NEAR(sample.gyro_rad_s[0], static_cast<double>(0.001f) * 1000.0 * std::numbers::pi / 180.0,
              1e-15);
}

TEST(KvhDecoderTiming, BufferedBytesAreReported) {
  KvhDecoder decoder;
  const auto stream = test::make_stream(3);
  (void)decoder.feed(stream);
  EXPECT_EQ(decoder.buffered_bytes(), 3 * kFormatASize);
  ImuSample sample;
  ASSERT_TRUE(decoder.next(sample));
  EXPECT_EQ(decoder.buffered_bytes(), 2 * kFormatASize);
  EXPECT_EQ(decoder.frame_index(), 0);
}

}  // namespace
}  // namespace gyrocompass::hal
