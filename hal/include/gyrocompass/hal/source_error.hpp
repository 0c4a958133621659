#pragma once

#include <stdexcept>

namespace gyrocompass::hal {

/// Thrown at construction/configuration time only (bad URI, missing file, bad option).
/// The message names the offending value and what is allowed.
class SourceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gyrocompass::hal
