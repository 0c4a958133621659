#pragma once
// Private helpers: float32 / uint16 in a chosen byte order (not installed).

#include <bit>
#include <cstdint>

namespace gyrocompass::hal::detail {

inline void put_u32(std::uint8_t* out, std::uint32_t value, bool big_endian) noexcept {
  for (int i = 0; i < 4; ++i) {
    const int shift = big_endian ? 8 * (3 - i) : 8 * i;
    out[i] = static_cast<std::uint8_t>(value >> shift);
  }
}

inline std::uint32_t get_u32(const std::uint8_t* in, bool big_endian) noexcept {
  std::uint32_t value = 0;
  for (int i = 0; i < 4; ++i) {
    const int shift = big_endian ? 8 * (3 - i) : 8 * i;
    value |= static_cast<std::uint32_t>(in[i]) << shift;
  }
  return value;
}

inline void put_u16(std::uint8_t* out, std::uint16_t value, bool big_endian) noexcept {
  out[big_endian ? 0 : 1] = static_cast<std::uint8_t>(value >> 8);
  out[big_endian ? 1 : 0] = static_cast<std::uint8_t>(value);
}

inline std::uint16_t get_u16(const std::uint8_t* in, bool big_endian) noexcept {
  const std::uint8_t high = in[big_endian ? 0 : 1];
  const std::uint8_t low = in[big_endian ? 1 : 0];
  return static_cast<std::uint16_t>((high << 8) | low);
}

inline void put_float(std::uint8_t* out, float value, bool big_endian) noexcept {
  put_u32(out, std::bit_cast<std::uint32_t>(value), big_endian);
}

inline float get_float(const std::uint8_t* in, bool big_endian) noexcept {
  return std::bit_cast<float>(get_u32(in, big_endian));
}

}  // namespace gyrocompass::hal::detail
