#pragma once

#include <dds/dds.h>

#include <stdexcept>
#include <string>
#include <string_view>

namespace gyrocompass::component::dds {

/// A failed Cyclone DDS call at construction or configuration time. Carries the dds_return_t,
/// its dds_strretcode() text and what was being done, e.g.
/// "creating writer for topic gyrocompass/Heading: Inconsistent policy (DDS_RETCODE -8)".
/// Never thrown from the sample loop: there, write results become Health counters.
class Error : public std::runtime_error {
 public:
  /// @param code  a negative dds_return_t (or a negative dds_entity_t from a dds_create_* call)
  /// @param doing what was attempted, e.g. "creating participant on domain 7"
  Error(dds_return_t code, std::string_view doing);

  [[nodiscard]] dds_return_t code() const noexcept { return code_; }
  /// dds_strretcode(code()), e.g. "Bad parameter".
  [[nodiscard]] const std::string& code_text() const noexcept { return code_text_; }
  [[nodiscard]] const std::string& doing() const noexcept { return doing_; }

 private:
  dds_return_t code_;
  std::string code_text_;
  std::string doing_;
};

/// Returns `result` when it is >= 0 (a success code or an entity handle), throws Error otherwise.
dds_return_t check(dds_return_t result, std::string_view doing);

}  // namespace gyrocompass::component::dds
