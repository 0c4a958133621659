#include "gyrocompass/component/dds/error.hpp"

#include <string>

namespace gyrocompass::component::dds {

namespace {

std::string describe(dds_return_t code, std::string_view doing) {
  std::string text(doing);
  text += ": ";
  text += dds_strretcode(code);
  text += " (DDS_RETCODE ";
  text += std::to_string(code);
  text += ")";
  return text;
}

}  // namespace

Error::Error(dds_return_t code, std::string_view doing)
    : std::runtime_error(describe(code, doing)),
      code_(code),
      code_text_(dds_strretcode(code)),
      doing_(doing) {}

dds_return_t check(dds_return_t result, std::string_view doing) {
  if (result < 0) throw Error(result, doing);
  return result;
}

}  // namespace gyrocompass::component::dds
