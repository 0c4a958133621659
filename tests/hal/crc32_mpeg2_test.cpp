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

/// The slicing-by-4 implementation this file tested before the slicing-by-16 rewrite, kept as a
/// second, differently structured reference.
std::uint32_t slicing_by_4_crc(std::span<const std::uint8_t> bytes) {
  static const auto tables = [] {
    std::array<std::array<std::uint32_t, 256>, 4> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t crc = i << 24;
      for (int bit = 0; bit < 8; ++bit) {
        crc = (crc & 0x80000000u) ? (crc << 1) ^ 0x04C11DB7u : crc << 1;
      }
      t[0][i] = crc;
    }
    for (std::size_t k = 1; k < t.size(); ++k) {
      for (std::size_t i = 0; i < 256; ++i) t[k][i] = (t[k - 1][i] << 8) ^ t[0][t[k - 1][i] >> 24];
    }
    return t;
  }();
  const std::uint8_t* data = bytes.data();
  std::size_t size = bytes.size();
  std::uint32_t crc = 0xFFFFFFFFu;
  for (; size >= 4; data += 4, size -= 4) {
    crc ^= (std::uint32_t{data[0]} << 24) | (std::uint32_t{data[1]} << 16) |
           (std::uint32_t{data[2]} << 8) | std::uint32_t{data[3]};
    crc = tables[3][crc >> 24] ^ tables[2][(crc >> 16) & 0xFFu] ^ tables[1][(crc >> 8) & 0xFFu] ^
          tables[0][crc & 0xFFu];
  }
  for (; size > 0; ++data, --size) crc = (crc << 8) ^ tables[0][((crc >> 24) ^ *data) & 0xFFu];
  return crc;
}

TEST(Crc32Mpeg2, MatchesTheSlicingBy4ImplementationOnRandomInputsOfLength0To64) {
  // GIVEN 200 random buffers for every length 0..64, at every alignment 0..7 of the start
  std::mt19937 rng(1750);
  std::vector<std::uint8_t> storage(64 + 8);
  for (std::size_t length = 0; length <= 64; ++length) {
    for (int trial = 0; trial < 200; ++trial) {
      for (auto& b : storage) b = static_cast<std::uint8_t>(rng());
      const auto bytes = std::span(storage).subspan(static_cast<std::size_t>(trial) % 8, length);
      // THEN the new CRC equals the old one and the bit-at-a-time one
      const std::uint32_t expected = slicing_by_4_crc(bytes);
      ASSERT_EQ(crc32_mpeg2(bytes), expected) << "length " << length << " trial " << trial;
      ASSERT_EQ(crc32_mpeg2_portable(bytes), expected) << "length " << length << " trial " << trial;
      ASSERT_EQ(crc32_mpeg2_clmul(bytes), expected) << "length " << length << " trial " << trial;
      ASSERT_EQ(bitwise_crc(bytes), expected) << "length " << length << " trial " << trial;
    }
  }
}

TEST(Crc32Mpeg2, CarryLessMultiplyPathMatchesThePortableOneOnLongInputs) {
  if (!crc32_mpeg2_clmul_available()) GTEST_SKIP() << "no PCLMULQDQ on this CPU or build";
  // GIVEN random buffers of 0..300 bytes (several 32-byte blocks plus every tail length)
  std::mt19937 rng(32);
  std::vector<std::uint8_t> buffer(300);
  for (int trial = 0; trial < 20; ++trial) {
    for (auto& b : buffer) b = static_cast<std::uint8_t>(rng());
    for (std::size_t length = 0; length <= buffer.size(); ++length) {
      const auto bytes = std::span(buffer).first(length);
      ASSERT_EQ(crc32_mpeg2_clmul(bytes), crc32_mpeg2_portable(bytes)) << "length " << length;
    }
  }
  // AND the all-ones and all-zero frames, whose products carry the most and the least
  const std::vector<std::uint8_t> ones(32, 0xFF);
  const std::vector<std::uint8_t> zeros(32, 0x00);
  EXPECT_EQ(crc32_mpeg2_clmul(ones), bitwise_crc(ones));
  EXPECT_EQ(crc32_mpeg2_clmul(zeros), bitwise_crc(zeros));
}

TEST(Crc32Mpeg2, VendorPacketMatchesEveryImplementation) {
  EXPECT_EQ(crc32_mpeg2_portable(std::span(test::kVendorPacket).first(32)), 0x4BFA34D8u);
  EXPECT_EQ(crc32_mpeg2_clmul(std::span(test::kVendorPacket).first(32)), 0x4BFA34D8u);
  const auto body = std::span(test::kVendorPacket).first(32);
  EXPECT_EQ(slicing_by_4_crc(body), 0x4BFA34D8u);
  EXPECT_EQ(bitwise_crc(body), 0x4BFA34D8u);
}

}  // namespace
}  // namespace gyrocompass::hal
