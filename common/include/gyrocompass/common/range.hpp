#pragma once

#include <stdexcept>

#include "gyrocompass/common/text.hpp"

namespace gyrocompass::common {

/// Configuration-time range check: throws std::invalid_argument
/// "<owner>: <field> = <value> is outside <range>" unless `ok`.
/// @param owner the settings' type, e.g. "AlignerConfig"
/// @param range the allowed values as the user should read them, e.g. "[0.01, 10] s"
inline void require_in_range(bool ok, const char* owner, const char* field, double value,
                             const char* range) {
  if (!ok) {
    throw std::invalid_argument(format("%s: %s = %.10g is outside %s", owner, field, value, range));
  }
}

}  // namespace gyrocompass::common
