#pragma once
// The text of a SourceError, for the tests of what a bad option, URI or file is told.

#include <string>

#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::hal::test {

/// The message of the SourceError that `f()` throws, or "(no error)" when it throws none.
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const SourceError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace gyrocompass::hal::test
