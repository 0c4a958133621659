#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include <gtest/gtest.h>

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

TEST(Crc32Mpeg2, MatchesBitwiseReferenceOnAllSingleBytes) {
  // Independent bit-at-a-time implementation of the same parameters.
  const auto bitwise = [](std::uint8_t byte) {
    std::uint32_t crc = 0xFFFFFFFFu ^ (std::uint32_t{byte} << 24);
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x80000000u) ? (crc << 1) ^ 0x04C11DB7u : crc << 1;
    }
    return crc;
  };
  for (int value = 0; value < 256; ++value) {
    const std::array<std::uint8_t, 1> byte{static_cast<std::uint8_t>(value)};
    ASSERT_EQ(crc32_mpeg2(byte), bitwise(byte[0])) << "byte " << value;
  }
}

}  // namespace
}  // namespace gyrocompass::hal
