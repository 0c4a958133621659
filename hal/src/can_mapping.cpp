#include "gyrocompass/hal/can_mapping.hpp"

#include <string>

#include "gyrocompass/hal/source_error.hpp"
#include "text_util.hpp"

namespace gyrocompass::hal {

std::string_view to_string(CanMapping mapping) noexcept {
  switch (mapping) {
    case CanMapping::kSequence:
      return "seq";
    case CanMapping::kFloat:
      return "float";
    case CanMapping::kFd:
      break;
  }
  return "fd";
}

CanMapping parse_can_mapping(std::string_view value, std::string_view key) {
  for (const CanMapping mapping : {CanMapping::kFd, CanMapping::kSequence, CanMapping::kFloat}) {
    if (detail::iequals(value, to_string(mapping))) return mapping;
  }
  throw SourceError("invalid value '" + std::string(value) + "' for option '" + std::string(key) +
                    "': expected fd (Format A in one CAN FD frame), seq (Format A in 6 classic "
                    "frames) or float (float32 dialect in 4 classic frames)");
}

}  // namespace gyrocompass::hal
