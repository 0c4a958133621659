#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "gyrocompass/hal/kvh_format_a.hpp"

namespace gyrocompass::hal {
namespace {

constexpr std::uint32_t kPolynomial = 0x04C11DB7u;
constexpr std::uint32_t kInit = 0xFFFFFFFFu;

using Table = std::array<std::uint32_t, 256>;

// Slicing-by-4 tables for the MSB-first (non-reflected) CRC: kTables[0][i] is the register
// after shifting byte i in; kTables[k][i] is the same followed by k zero bytes, so four input
// bytes are folded in with four independent look-ups.
constexpr std::array<Table, 4> make_tables() noexcept {
  std::array<Table, 4> tables{};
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

constexpr std::array<Table, 4> kTables = make_tables();

constexpr std::uint32_t crc_of(const std::uint8_t* data, std::size_t size) noexcept {
  std::uint32_t crc = kInit;
  for (; size >= 4; data += 4, size -= 4) {
    crc ^= (std::uint32_t{data[0]} << 24) | (std::uint32_t{data[1]} << 16) |
           (std::uint32_t{data[2]} << 8) | std::uint32_t{data[3]};
    crc = kTables[3][crc >> 24] ^ kTables[2][(crc >> 16) & 0xFFu] ^ kTables[1][(crc >> 8) & 0xFFu] ^
          kTables[0][crc & 0xFFu];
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

}  // namespace

std::uint32_t crc32_mpeg2(std::span<const std::uint8_t> bytes) noexcept {
  return crc_of(bytes.data(), bytes.size());
}

}  // namespace gyrocompass::hal
