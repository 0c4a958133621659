#include "gyrocompass/hal/kvh_format_a.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

namespace gyrocompass::hal {
namespace {

constexpr std::size_t kGyroOffset = 4;
constexpr std::size_t kAccelOffset = 16;
constexpr std::size_t kStatusOffset = 28;
constexpr std::size_t kSequenceOffset = 29;
constexpr std::size_t kTemperatureOffset = 30;
constexpr std::size_t kCrcOffset = 32;

void put_u32(std::uint8_t* out, std::uint32_t value) noexcept {
  out[0] = static_cast<std::uint8_t>(value >> 24);
  out[1] = static_cast<std::uint8_t>(value >> 16);
  out[2] = static_cast<std::uint8_t>(value >> 8);
  out[3] = static_cast<std::uint8_t>(value);
}

std::uint32_t get_u32(const std::uint8_t* in) noexcept {
  return (std::uint32_t{in[0]} << 24) | (std::uint32_t{in[1]} << 16) | (std::uint32_t{in[2]} << 8) |
         std::uint32_t{in[3]};
}

}  // namespace

std::array<std::uint8_t, kFormatASize> encode_format_a(const KvhFrame& frame) noexcept {
  std::array<std::uint8_t, kFormatASize> out{};
  std::copy(kFormatAHeader.begin(), kFormatAHeader.end(), out.begin());
  for (std::size_t axis = 0; axis < 3; ++axis) {
    put_u32(&out[kGyroOffset + 4 * axis], std::bit_cast<std::uint32_t>(frame.gyro[axis]));
    put_u32(&out[kAccelOffset + 4 * axis], std::bit_cast<std::uint32_t>(frame.accel_g[axis]));
  }
  out[kStatusOffset] = frame.status;
  out[kSequenceOffset] = frame.sequence;
  const auto temperature = std::bit_cast<std::uint16_t>(frame.temperature);
  out[kTemperatureOffset] = static_cast<std::uint8_t>(temperature >> 8);
  out[kTemperatureOffset + 1] = static_cast<std::uint8_t>(temperature);
  put_u32(&out[kCrcOffset], crc32_mpeg2(std::span<const std::uint8_t>(out.data(), kCrcOffset)));
  return out;
}

std::optional<KvhFrame> parse_format_a(std::span<const std::uint8_t, kFormatASize> bytes) noexcept {
  if (!std::equal(kFormatAHeader.begin(), kFormatAHeader.end(), bytes.begin())) {
    return std::nullopt;
  }
  if (crc32_mpeg2(bytes.first<kCrcOffset>()) != get_u32(&bytes[kCrcOffset])) {
    return std::nullopt;
  }
  KvhFrame frame;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    frame.gyro[axis] = std::bit_cast<float>(get_u32(&bytes[kGyroOffset + 4 * axis]));
    frame.accel_g[axis] = std::bit_cast<float>(get_u32(&bytes[kAccelOffset + 4 * axis]));
  }
  frame.status = bytes[kStatusOffset];
  frame.sequence = bytes[kSequenceOffset];
  frame.temperature = std::bit_cast<std::int16_t>(static_cast<std::uint16_t>(
      (std::uint16_t{bytes[kTemperatureOffset]} << 8) | bytes[kTemperatureOffset + 1]));
  return frame;
}

}  // namespace gyrocompass::hal
