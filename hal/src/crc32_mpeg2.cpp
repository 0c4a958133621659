#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "gyrocompass/hal/kvh_format_a.hpp"

namespace gyrocompass::hal {
namespace {

constexpr std::uint32_t kPolynomial = 0x04C11DB7u;
constexpr std::uint32_t kInit = 0xFFFFFFFFu;
constexpr std::size_t kSlices = 16;

using Table = std::array<std::uint32_t, 256>;

// Slicing-by-16 tables for the MSB-first (non-reflected) CRC: kTables[0][i] is the register
// after shifting byte i into a zero register; kTables[k][i] is the same followed by k zero
// bytes. A 16-byte block is folded in with 16 independent look-ups (the byte at position j of the
// block is followed by 15 - j bytes, so it uses kTables[15 - j]); the look-ups do not depend on
// each other, only the XOR tree at the end does, which keeps the dependency chain per block short.
// 16 KiB of tables: they stay in L1 on the decode path, where the CRC is the main per-frame cost.
constexpr std::array<Table, kSlices> make_tables() noexcept {
  std::array<Table, kSlices> tables{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t crc = i << 24;
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x80000000u) ? (crc << 1) ^ kPolynomial : crc << 1;
    }
    tables[0][i] = crc;
  }
  for (std::size_t k = 1; k < tables.size(); ++k) {
    for (std::size_t i = 0; i < 256; ++i) {
      const std::uint32_t previous = tables[k - 1][i];
      tables[k][i] = (previous << 8) ^ tables[0][previous >> 24];
    }
  }
  return tables;
}

constexpr std::array<Table, kSlices> kTables = make_tables();

constexpr std::uint32_t load_be32(const std::uint8_t* p) noexcept {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

// Look-ups of the four bytes of `word` (big-endian order) placed `after` bytes before the end of
// their block: byte 0 of the word is followed by after + 3 bytes.
constexpr std::uint32_t fold_word(std::uint32_t word, std::size_t after) noexcept {
  return kTables[after + 3][word >> 24] ^ kTables[after + 2][(word >> 16) & 0xFFu] ^
         kTables[after + 1][(word >> 8) & 0xFFu] ^ kTables[after][word & 0xFFu];
}

constexpr std::uint32_t crc_of(const std::uint8_t* data, std::size_t size) noexcept {
  std::uint32_t crc = kInit;
  for (; size >= kSlices; data += kSlices, size -= kSlices) {
    const std::uint32_t w0 = load_be32(data) ^ crc;
    const std::uint32_t w1 = load_be32(data + 4);
    const std::uint32_t w2 = load_be32(data + 8);
    const std::uint32_t w3 = load_be32(data + 12);
    crc = (fold_word(w0, 12) ^ fold_word(w1, 8)) ^ (fold_word(w2, 4) ^ fold_word(w3, 0));
  }
  for (; size >= 4; data += 4, size -= 4) {
    crc = fold_word(load_be32(data) ^ crc, 0);
  }
  for (; size > 0; ++data, --size) {
    crc = (crc << 8) ^ kTables[0][((crc >> 24) ^ *data) & 0xFFu];
  }
  return crc;  // xorout 0
}

constexpr bool check_value_matches() noexcept {
  constexpr std::array<std::uint8_t, 9> kCheck{'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  return crc_of(kCheck.data(), kCheck.size()) == 0x0376E6E7u;
}
static_assert(check_value_matches(), "CRC-32/MPEG-2 check value");

constexpr bool vendor_packet_matches() noexcept {
  // Bytes 0-31 of the vendor's Format A sample packet; its trailer is 0x4BFA34D8.
  constexpr std::array<std::uint8_t, 32> kPacket{0xFE, 0x81, 0xFF, 0x55, 0x37, 0xA9, 0x6A, 0x6E,
                                                 0x38, 0x58, 0x6C, 0x1F, 0xB7, 0x5B, 0xF8, 0x62,
                                                 0xBF, 0x80, 0x3E, 0x78, 0xBB, 0x65, 0x0D, 0x28,
                                                 0x3B, 0x0A, 0x37, 0xAC, 0x77, 0x3D, 0x00, 0x28};
  return crc_of(kPacket.data(), kPacket.size()) == 0x4BFA34D8u;
}
static_assert(vendor_packet_matches(), "CRC-32/MPEG-2 of the KVH vendor packet");

}  // namespace

std::uint32_t crc32_mpeg2(std::span<const std::uint8_t> bytes) noexcept {
  return crc_of(bytes.data(), bytes.size());
}

}  // namespace gyrocompass::hal
