#pragma once

#include <cstdint>
#include <string_view>

namespace gyrocompass::hal {

/// Link state of a live IMU (serial port, CAN interface), as reported in SourceHealth.
enum class DeviceState : std::uint8_t {
  kNotApplicable = 0,  ///< not a live device (file playback, simulator)
  kConnected = 1,      ///< open, bytes arriving
  kStalled = 2,        ///< open, but no bytes for longer than the stall limit
  kDisconnected = 3,   ///< the link was lost (I/O error, hang-up, long stall); a reopen is due
  kReconnecting = 4,   ///< reopening failed at least once; retrying with exponential backoff
};

/// "n/a", "connected", "stalled", "disconnected" or "reconnecting".
[[nodiscard]] std::string_view to_string(DeviceState state) noexcept;

}  // namespace gyrocompass::hal
