#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace gyrocompass::hal {

/// Largest CAN FD payload [bytes]; classic CAN carries up to 8.
inline constexpr std::size_t kCanFdMaxData = 64;
inline constexpr std::size_t kCanClassicMaxData = 8;
/// Largest identifiers: 11-bit standard, 29-bit extended.
inline constexpr std::uint32_t kCanStandardIdMax = 0x7FF;
inline constexpr std::uint32_t kCanExtendedIdMax = 0x1FFFFFFF;

/// One CAN or CAN FD data frame, independent of the socket API (the pure decoders use it; the
/// SocketCAN channel converts struct can_frame / canfd_frame to it).
struct CanFrame {
  std::uint32_t id = 0;   ///< identifier without flag bits
  bool extended = false;  ///< 29-bit identifier
  bool fd = false;        ///< CAN FD frame (up to 64 bytes)
  std::uint8_t len = 0;   ///< payload bytes: 0..8 classic; 0..8, 12, 16, 20, 24, 32, 48, 64 FD
  std::array<std::uint8_t, kCanFdMaxData> data{};
};

}  // namespace gyrocompass::hal
