#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "gyrocompass/hal/kvh_format_a.hpp"

namespace gyrocompass::hal {
namespace {

constexpr std::uint32_t kPolynomial = 0x04C11DB7u;
constexpr std::uint32_t kInit = 0xFFFFFFFFu;

// Table for the MSB-first (non-reflected) CRC: entry i = CRC register after shifting byte i in.
constexpr std::array<std::uint32_t, 256> make_table() noexcept {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t crc = i << 24;
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x80000000u) ? (crc << 1) ^ kPolynomial : crc << 1;
    }
    table[i] = crc;
  }
  return table;
}

constexpr std::array<std::uint32_t, 256> kTable = make_table();

constexpr std::uint32_t crc_of(const std::uint8_t* data, std::size_t size) noexcept {
  std::uint32_t crc = kInit;
  for (std::size_t i = 0; i < size; ++i) {
    crc = (crc << 8) ^ kTable[((crc >> 24) ^ data[i]) & 0xFFu];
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
