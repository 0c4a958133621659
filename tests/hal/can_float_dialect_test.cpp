// The classic-CAN float32 dialect: four frames per sample, little or big endian.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>

#include "gyrocompass/hal/can_encoding.hpp"
#include "gyrocompass/hal/can_float_assembler.hpp"
#include "gyrocompass/hal/can_format_a_decoder.hpp"
#include "gyrocompass/hal/kvh_decoder.hpp"

namespace gyrocompass::hal {
namespace {

CanMappingConfig float_mapping(CanByteOrder order) {
  CanMappingConfig config;
  config.mapping = CanMapping::kFloat;
  config.float_ids = {0x101, 0x102, 0x103, 0x104};
  config.byte_order = order;
  return config;
}

CanFloatSample earth_rate_sample(std::uint8_t sequence) {
  CanFloatSample sample;
  sample.gyro_rad_s = {4.78e-5f, 0.0f, -5.50e-5f};  // earth rate at 49 deg, level, heading 0
  sample.accel_m_s2 = {0.001f, -0.002f, -9.8086f};
  sample.status = 0x77;
  sample.sequence = sequence;
  sample.temperature_centi_c = 4012;
  return sample;
}

TEST(CanFloatDialect, LayoutIsAsDocumented) {
  const auto little = encode_can_float(earth_rate_sample(9), float_mapping(CanByteOrder::kLittle));
  const auto big = encode_can_float(earth_rate_sample(9), float_mapping(CanByteOrder::kBig));
  const auto bits = std::bit_cast<std::uint32_t>(4.78e-5f);
  EXPECT_EQ(little[0].id, 0x101u);
  EXPECT_EQ(little[3].id, 0x104u);
  EXPECT_EQ(little[0].len, 8);
  EXPECT_EQ(little[0].data[0], bits & 0xFF);  // little endian: LSB first
  EXPECT_EQ(big[0].data[0], bits >> 24);      // big endian: MSB first
  EXPECT_EQ(little[1].data[4], 0x77);         // status
  EXPECT_EQ(little[1].data[5], 9);            // sequence
  EXPECT_EQ(little[3].data[4], 4012 & 0xFF);  // temperature, 0.01 degC
  EXPECT_EQ(big[3].data[4], 4012 >> 8);
  EXPECT_EQ(little[3].data[6], 9);  // sequence again
}

class CanFloatRoundTrip : public ::testing::TestWithParam<CanByteOrder> {};

TEST_P(CanFloatRoundTrip, SampleSurvivesToTheImuSample) {
  // GIVEN a sample encoded in the dialect
  const auto config = float_mapping(GetParam());
  const auto frames = encode_can_float(earth_rate_sample(3), config);
  // WHEN received and decoded as Format A in rate / C_100 format
  CanFormatADecoder decoder(config);
  const std::array<std::uint8_t, kFormatASize>* message = nullptr;
  for (const auto& frame : frames) message = decoder.push(frame);
  ASSERT_NE(message, nullptr);
  KvhDecoderConfig kvh;
  kvh.rotation = RotationFormat::kRate;
  kvh.temperature_units = TemperatureUnits::kCentiCelsius;
  KvhDecoder kvh_decoder(kvh);
  (void)kvh_decoder.feed(*message);
  ImuSample sample;
  ASSERT_TRUE(kvh_decoder.next(sample));
  // THEN float32 precision is kept: earth rate to 1e-12 rad/s, accel to 1e-6 m/s^2
  EXPECT_NEAR(sample.gyro_rad_s[0], 4.78e-5, 1e-12);
  EXPECT_NEAR(sample.gyro_rad_s[2], -5.50e-5, 1e-12);
  EXPECT_NEAR(sample.accel_m_s2[2], -9.8086, 1e-5);
  EXPECT_NEAR(sample.accel_m_s2[0], 0.001, 1e-8);
  EXPECT_NEAR(sample.temperature_c, 40.12, 1e-9);
  EXPECT_EQ(sample.sequence, 3);
}

INSTANTIATE_TEST_SUITE_P(ByteOrders, CanFloatRoundTrip,
                         ::testing::Values(CanByteOrder::kLittle, CanByteOrder::kBig));

TEST(CanFloatDialect, OutOfOrderOrMismatchedFramesDropTheSample) {
  const auto config = float_mapping(CanByteOrder::kLittle);
  const auto a = encode_can_float(earth_rate_sample(1), config);
  const auto b = encode_can_float(earth_rate_sample(2), config);
  CanFloatAssembler assembler(config);
  // accel XY lost: accel Z arrives when accel XY is expected
  (void)assembler.push(CanFloatFrame::kGyroXY, a[0]);
  (void)assembler.push(CanFloatFrame::kGyroZStatus, a[1]);
  EXPECT_EQ(assembler.push(CanFloatFrame::kAccelZTemperature, a[3]), nullptr);
  EXPECT_EQ(assembler.dropped(), 1u);
  // the tail of sample 1 after the head of sample 2: sequence bytes disagree
  (void)assembler.push(CanFloatFrame::kGyroXY, b[0]);
  (void)assembler.push(CanFloatFrame::kGyroZStatus, b[1]);
  (void)assembler.push(CanFloatFrame::kAccelXY, a[2]);
  EXPECT_EQ(assembler.push(CanFloatFrame::kAccelZTemperature, a[3]), nullptr);
  EXPECT_EQ(assembler.dropped(), 2u);
  // a short frame is malformed
  CanFrame short_frame = a[0];
  short_frame.len = 4;
  EXPECT_EQ(assembler.push(CanFloatFrame::kGyroXY, short_frame), nullptr);
  EXPECT_EQ(assembler.malformed(), 1u);
  // a complete sample after all that
  for (std::size_t i = 0; i < 3; ++i) {
    (void)assembler.push(static_cast<CanFloatFrame>(i), b[i]);
  }
  EXPECT_NE(assembler.push(CanFloatFrame::kAccelZTemperature, b[3]), nullptr);
  EXPECT_EQ(assembler.messages(), 1u);
}

}  // namespace
}  // namespace gyrocompass::hal
