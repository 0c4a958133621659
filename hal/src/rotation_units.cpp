#include "gyrocompass/hal/rotation_units.hpp"

#include <string>

#include "gyrocompass/hal/source_error.hpp"
#include "text_util.hpp"

namespace gyrocompass::hal {

std::string_view to_string(RotationUnits units) noexcept {
  return units == RotationUnits::kDeg ? "deg" : "rad";
}

RotationUnits parse_rotation_units(std::string_view value, std::string_view key) {
  if (detail::iequals(value, "rad")) return RotationUnits::kRad;
  if (detail::iequals(value, "deg")) return RotationUnits::kDeg;
  throw SourceError("invalid value '" + std::string(value) + "' for option '" + std::string(key) +
                    "': expected rad or deg (the device =ROTUNITS setting)");
}

}  // namespace gyrocompass::hal
