#pragma once

#include <string_view>

namespace gyrocompass::hal {

/// What the gyro fields of the stream hold (device =ROTFMT).
enum class RotationFormat {
  kDelta,  ///< delta angle per sample [rad] (device default)
  kRate,   ///< angular rate [rad/s]
};

/// "delta" or "rate".
[[nodiscard]] std::string_view to_string(RotationFormat format) noexcept;

/// Parses "delta" or "rate" (case-insensitive). Throws SourceError naming the value and the
/// allowed forms otherwise; `key` is the option name quoted in the message (e.g. "rotfmt").
[[nodiscard]] RotationFormat parse_rotation_format(std::string_view value,
                                                   std::string_view key = "rotfmt");

}  // namespace gyrocompass::hal
