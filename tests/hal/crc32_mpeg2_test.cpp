#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <span>
#include <string_view>
#include <vector>

#include "frame_builder.hpp"
#include "gyrocompass/hal/kvh_format_a.hpp"

namespace gyrocompass::hal {
namespace {

std::uint32_t crc_of(std::string_view text) {
  return crc32_mpeg2(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

TEST(Crc32Mpeg2, CatalogueCheckValue) {
  // GIVEN the standard CRC catalogue input WHEN hashed THEN the published check value
  EXPECT_EQ(crc_of("123456789"), 0x0376E6E7u);
}

TEST(Crc32Mpeg2, EmptyInputIsTheInitValue) {
  // No reflection and xorout 0: the register is returned untouched.
  EXPECT_EQ(crc32_mpeg2({}), 0xFFFFFFFFu);
}

TEST(Crc32Mpeg2, VendorPacketCrcMatchesItsTrailer) {
  EXPECT_EQ(crc32_mpeg2(std::span(test::kVendorPacket).first(32)), 0x4BFA34D8u);
}

/// Independent bit-at-a-time implementation of the same parameters.
std::uint32_t bitwise_crc(std::span<const std::uint8_t> bytes) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (const std::uint8_t byte : bytes) {
    crc ^= std::uint32_t{byte} << 24;
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x80000000u) ? (crc << 1) ^ 0x04C11DB7u : crc << 1;
    }
  }
  return crc;
}

TEST(Crc32Mpeg2, MatchesBitwiseReferenceOnAllSingleBytes) {
  for (int value = 0; value < 256; ++value) {
    const std::array<std::uint8_t, 1> byte{static_cast<std::uint8_t>(value)};
    ASSERT_EQ(crc32_mpeg2(byte), bitwise_crc(byte)) << "byte " << value;
  }
}

TEST(Crc32Mpeg2, MatchesBitwiseReferenceOnRandomBuffersOfEveryLength) {
  std::mt19937 rng(5);
  std::vector<std::uint8_t> buffer(100);
  for (auto& b : buffer) b = static_cast<std::uint8_t>(rng());
  for (std::size_t length = 0; length <= buffer.size(); ++length) {
    const auto bytes = std::span(buffer).first(length);
    ASSERT_EQ(crc32_mpeg2(bytes), bitwise_crc(bytes)) << "length " << length;
  }
}

}  // namespace
}  // namespace gyrocompass::hal
