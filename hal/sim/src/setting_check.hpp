#pragma once

#include <cstdio>
#include <string>

#include "gyrocompass/hal/option_values.hpp"
#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::hal::sim {

/// Throws SourceError "invalid <what> setting <field> = <value>: expected <range>" when value is
/// outside range (what: "trajectory", "DVL", "depth sensor").
inline void check_setting(const char* what, const std::string& field, double value,
                          const NumberRange& range) {
  if (range.contains(value)) return;
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  throw SourceError("invalid " + std::string(what) + " setting " + field + " = " + text +
                    ": expected " + to_string(range));
}

}  // namespace gyrocompass::hal::sim
