#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "gyrocompass/hal/can_frame.hpp"

namespace gyrocompass::hal {

/// How a Format A message travels over CAN (docs/can.md).
enum class CanMapping {
  kFd,        ///< "fd": the 36 bytes in one CAN FD frame of 48 bytes (12 zero bytes of padding)
  kSequence,  ///< "seq": six classic frames, byte 0 = counter << 3 | index, 7 bytes each
  kFloat,     ///< "float": four classic frames of float32 rate/accel (a dialect, not KVH bytes)
};

/// "fd", "seq" or "float".
[[nodiscard]] std::string_view to_string(CanMapping mapping) noexcept;
/// Parses fd, seq or float (case-insensitive); throws SourceError naming the value and the
/// allowed forms.
[[nodiscard]] CanMapping parse_can_mapping(std::string_view value,
                                           std::string_view key = "mapping");

/// Byte order of the float dialect's float32 and int16 fields.
enum class CanByteOrder { kLittle, kBig };

/// Frames of the float dialect, in transmission order.
enum class CanFloatFrame : std::uint8_t {
  kGyroXY = 0,
  kGyroZStatus = 1,
  kAccelXY = 2,
  kAccelZTemperature = 3
};

/// Identifiers and options of a mapping.
struct CanMappingConfig {
  CanMapping mapping = CanMapping::kFd;
  bool extended = false;     ///< 29-bit identifiers
  std::uint32_t id = 0x0A0;  ///< fd/seq: the message identifier
  /// float: identifiers of gyro XY, gyro Z + status, accel XY, accel Z + temperature.
  std::array<std::uint32_t, 4> float_ids{0x0A1, 0x0A2, 0x0A3, 0x0A4};
  CanByteOrder byte_order = CanByteOrder::kLittle;  ///< float dialect only
};

/// Default identifiers: fd 0x0A0, seq 0x0A8, float 0x0A1..0x0A4 (docs/can.md).
inline constexpr std::uint32_t kCanDefaultFdId = 0x0A0;
inline constexpr std::uint32_t kCanDefaultSequenceId = 0x0A8;

/// Sequence mapping: frames per message, Format A bytes per frame, counter modulus.
inline constexpr std::size_t kCanSequenceFrames = 6;
inline constexpr std::size_t kCanSequenceBytesPerFrame = 7;
inline constexpr std::uint8_t kCanSequenceCounterModulus = 32;
/// FD mapping: the CAN FD length that holds 36 bytes.
inline constexpr std::uint8_t kCanFdFormatALength = 48;

}  // namespace gyrocompass::hal
