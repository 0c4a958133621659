#pragma once

#include <string_view>

namespace gyrocompass::hal {

/// Angle unit of the gyro fields of a Format A stream (device =ROTUNITS).
enum class RotationUnits {
  kRad,  ///< radians (delta) or rad/s (rate); device default
  kDeg,  ///< degrees (delta) or deg/s (rate)
};

/// "rad" or "deg".
[[nodiscard]] std::string_view to_string(RotationUnits units) noexcept;

/// Parses "rad" or "deg" (case-insensitive). Throws SourceError naming the value and the allowed
/// forms; `key` is the option name quoted in the message.
[[nodiscard]] RotationUnits parse_rotation_units(std::string_view value,
                                                 std::string_view key = "rotunits");

}  // namespace gyrocompass::hal
