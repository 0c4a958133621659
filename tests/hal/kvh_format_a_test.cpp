#include "gyrocompass/hal/kvh_format_a.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "frame_builder.hpp"

namespace gyrocompass::hal {
namespace {

TEST(FormatA, VendorSamplePacketDecodesToTheManualValues) {
  // GIVEN the vendor sample packet WHEN parsed
  const auto frame = parse_format_a(test::kVendorPacket);
  // THEN every field matches the manual (values quoted to 7 significant digits)
  ASSERT_TRUE(frame.has_value());
  EXPECT_NEAR(frame->gyro[0], 2.019593e-5, 5e-12);
  EXPECT_NEAR(frame->gyro[1], 5.159911e-5, 5e-12);
  EXPECT_NEAR(frame->gyro[2], -1.311125e-5, 5e-12);
  EXPECT_NEAR(frame->accel_g[0], -1.001906, 5e-7);
  EXPECT_NEAR(frame->accel_g[1], -0.003495, 5e-7);
  EXPECT_NEAR(frame->accel_g[2], 0.002109, 5e-7);
  EXPECT_EQ(frame->status, 0x77);
  EXPECT_EQ(frame->sequence, 61);
  EXPECT_EQ(frame->temperature, 40);
}

TEST(FormatA, EncodeRoundTripsTheVendorPacketByteForByte) {
  const auto frame = parse_format_a(test::kVendorPacket);
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(encode_format_a(*frame), test::kVendorPacket);
}

TEST(FormatA, EncodeIsBigEndianWithHeaderAndCrc) {
  KvhFrame frame;
  frame.gyro = {1.0f, -2.0f, 0.0f};     // 0x3F800000, 0xC0000000, 0
  frame.accel_g = {0.5f, 0.0f, -1.0f};  // 0x3F000000, 0, 0xBF800000
  frame.status = 0x75;
  frame.sequence = 127;
  frame.temperature = -300;  // 0xFED4
  const auto bytes = encode_format_a(frame);
  const std::array<std::uint8_t, 32> expected_body{0xFE, 0x81, 0xFF, 0x55, 0x3F, 0x80, 0x00, 0x00,
                                                   0xC0, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                                                   0x3F, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                                                   0xBF, 0x80, 0x00, 0x00, 0x75, 0x7F, 0xFE, 0xD4};
  for (std::size_t i = 0; i < expected_body.size(); ++i) EXPECT_EQ(bytes[i], expected_body[i]) << i;
  const std::uint32_t crc = crc32_mpeg2(std::span(bytes).first(32));
  EXPECT_EQ(bytes[32], crc >> 24);
  EXPECT_EQ(bytes[33], (crc >> 16) & 0xFF);
  EXPECT_EQ(bytes[34], (crc >> 8) & 0xFF);
  EXPECT_EQ(bytes[35], crc & 0xFF);
  const auto parsed = parse_format_a(bytes);
  ASSERT_TRUE(parsed.has_value());
  EXPECT_EQ(parsed->temperature, -300);
  EXPECT_EQ(parsed->sequence, 127);
  EXPECT_EQ(parsed->status, 0x75);
  EXPECT_EQ(parsed->gyro[1], -2.0f);
}

TEST(FormatA, RejectsAnyFlippedBit) {
  // GIVEN the vendor packet with one bit flipped anywhere WHEN parsed THEN rejected (header
  // or CRC), because CRC-32 detects every single-bit error.
  for (std::size_t byte = 0; byte < kFormatASize; ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      auto broken = test::kVendorPacket;
      broken[byte] = static_cast<std::uint8_t>(broken[byte] ^ (1u << bit));
      ASSERT_FALSE(parse_format_a(broken).has_value()) << "byte " << byte << " bit " << bit;
    }
  }
}

TEST(FormatA, FormatBHeaderIsNotFormatA) {
  auto other = test::kVendorPacket;
  other[3] = 0x56;
  EXPECT_FALSE(parse_format_a(other).has_value());
}

TEST(FormatA, SpecialFloatsSurviveTheRoundTrip) {
  KvhFrame frame;
  frame.gyro = {std::numeric_limits<float>::denorm_min(), -0.0f, std::numeric_limits<float>::max()};
  const auto parsed = parse_format_a(encode_format_a(frame));
  ASSERT_TRUE(parsed.has_value());
  EXPECT_EQ(parsed->gyro[0], std::numeric_limits<float>::denorm_min());
  EXPECT_TRUE(std::signbit(parsed->gyro[1]));
  EXPECT_EQ(parsed->gyro[2], std::numeric_limits<float>::max());
}

}  // namespace
}  // namespace gyrocompass::hal
