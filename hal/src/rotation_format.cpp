#include "gyrocompass/hal/rotation_format.hpp"

#include <string>

#include "gyrocompass/hal/source_error.hpp"
#include "text_util.hpp"

namespace gyrocompass::hal {

std::string_view to_string(RotationFormat format) noexcept {
  return format == RotationFormat::kRate ? "rate" : "delta";
}

RotationFormat parse_rotation_format(std::string_view value, std::string_view key) {
  if (detail::iequals(value, "delta")) return RotationFormat::kDelta;
  if (detail::iequals(value, "rate")) return RotationFormat::kRate;
  throw SourceError("invalid value '" + std::string(value) + "' for option '" + std::string(key) +
                    "': expected delta (angle per sample, rad) or rate (rad/s)");
}

}  // namespace gyrocompass::hal
