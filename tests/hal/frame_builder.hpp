#pragma once
// Builds Format A byte streams for decoder tests.

#include <array>
#include <cstdint>
#include <vector>

#include "gyrocompass/hal/kvh_format_a.hpp"

namespace gyrocompass::hal::test {

/// The vendor's sample packet (KVH 1775 manual, Format A):
/// FE81FF55 37A96A6E 38586C1F B75BF862 BF803E78 BB650D28 3B0A37AC 77 3D 0028 4BFA34D8.
inline constexpr std::array<std::uint8_t, kFormatASize> kVendorPacket{
    0xFE, 0x81, 0xFF, 0x55, 0x37, 0xA9, 0x6A, 0x6E, 0x38, 0x58, 0x6C, 0x1F,
    0xB7, 0x5B, 0xF8, 0x62, 0xBF, 0x80, 0x3E, 0x78, 0xBB, 0x65, 0x0D, 0x28,
    0x3B, 0x0A, 0x37, 0xAC, 0x77, 0x3D, 0x00, 0x28, 0x4B, 0xFA, 0x34, 0xD8};

/// A frame with recognisable values: gyro = (1, 2, 3) * 1e-5 * (seq + 1), accel = (0, 0, -1) g.
inline KvhFrame make_frame(std::uint8_t sequence, std::uint8_t status = 0x77) {
  KvhFrame frame;
  const float scale = 1e-5f * static_cast<float>(sequence + 1);
  frame.gyro = {1.0f * scale, 2.0f * scale, 3.0f * scale};
  frame.accel_g = {0.001f * static_cast<float>(sequence), 0.0f, -1.0f};
  frame.status = status;
  frame.sequence = sequence;
  frame.temperature = 40;
  return frame;
}

inline void append(std::vector<std::uint8_t>& stream, const KvhFrame& frame) {
  const auto bytes = encode_format_a(frame);
  stream.insert(stream.end(), bytes.begin(), bytes.end());
}

inline void append(std::vector<std::uint8_t>& stream, const std::vector<std::uint8_t>& bytes) {
  stream.insert(stream.end(), bytes.begin(), bytes.end());
}

/// Frames with consecutive sequence numbers first, first + 1, ... (wrapping at 128).
inline std::vector<std::uint8_t> make_stream(int count, int first = 0) {
  std::vector<std::uint8_t> stream;
  for (int i = 0; i < count; ++i)
    append(stream, make_frame(static_cast<std::uint8_t>((first + i) % 128)));
  return stream;
}

}  // namespace gyrocompass::hal::test
