#pragma once

// Internal: the one table of configuration keys. Parsing (config.cpp), validation, the YAML
// writer and the documentation table (schema.cpp) all iterate over it; nothing lists keys by hand.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gyrocompass/config/config.hpp"
#include "gyrocompass/config/schema.hpp"

namespace gyrocompass::config::detail {

/// kStringList: a YAML list of strings, each one of `choices`, its length within `bounds`, no
/// repeats; the accessors are get_string/set_string with the items joined by ",".
enum class Kind : std::uint8_t { kString, kNumber, kInteger, kVector3, kStringList };

struct Entry {
  std::string_view key = {};  ///< dotted YAML path
  Kind kind = Kind::kNumber;
  Bounds bounds;
  std::string_view unit = {};         ///< "" when dimensionless
  std::string_view description = {};  ///< one line, no trailing period
  /// Strings only: the allowed characters, as shown to the user ("" = any), and the test.
  std::string_view charset = {};
  bool (*char_ok)(char) = nullptr;
  /// Strings only: the allowed values (empty = any string within bounds/charset).
  std::span<const std::string_view> choices = {};
  /// Accessors; only those of `kind` are set (numbers and integers share get/set_number).
  std::string (*get_string)(const Config&) = nullptr;
  void (*set_string)(Config&, const std::string&) = nullptr;
  double (*get_number)(const Config&) = nullptr;
  void (*set_number)(Config&, double) = nullptr;
  Eigen::Vector3d (*get_vector)(const Config&) = nullptr;
  void (*set_vector)(Config&, const Eigen::Vector3d&) = nullptr;
  /// Numbers only: the value must be <= the value of this key ("" = no such constraint).
  std::string_view at_most_key = {};
};

struct Section {
  std::string_view key;               ///< dotted path of the map
  std::string_view description = {};  ///< one line, no trailing period
};

/// All keys, in file order; keys of one section are contiguous.
[[nodiscard]] std::span<const Entry> entries();
/// All sections (maps that hold keys), in file order.
[[nodiscard]] std::span<const Section> sections();
[[nodiscard]] const Entry* find_entry(std::string_view key);
[[nodiscard]] const Section* find_section(std::string_view key);
/// The direct children of a section ("" = top level), e.g. "window_s, block_s, ...".
[[nodiscard]] std::string child_names(std::string_view section);

/// "number", "integer", "string", "list of 3 numbers".
[[nodiscard]] std::string type_name(const Entry& e);
/// The items of a kStringList value ("hdt,ths" -> {"hdt", "ths"}; "" -> {}).
[[nodiscard]] std::vector<std::string> split_list(std::string_view joined);
/// Why the items of a kStringList value are not allowed, or nullopt.
[[nodiscard]] std::optional<std::string> check_list(const Entry& e,
                                                    const std::vector<std::string>& items);
/// "[-89, 89]", "(0, 10]", "each in [-1, 1]", "1..64 chars of [A-Za-z0-9_.-]"; with
/// `with_unit`, the unit follows ("[-89, 89] deg"); a constraint on another key is appended
/// (", <= alignment.window_s").
[[nodiscard]] std::string range_text(const Entry& e, bool with_unit);

/// Shortest decimal text that reads back as x ("49", "0.012", "2e-5").
[[nodiscard]] std::string format_number(double x);
/// The same with a decimal point always present ("49.0", "2.0e-5"): YAML 1.1 readers
/// (PyYAML) take "2e-5" for a string.
[[nodiscard]] std::string format_yaml_float(double x);
/// Double-quoted YAML/JSON string with escapes.
[[nodiscard]] std::string quote(std::string_view s);

/// The value of `e` in `config` as YAML text. For converted keys (noise in datasheet units)
/// this is the shortest text that, set again, reproduces the stored value exactly.
[[nodiscard]] std::string value_yaml(const Entry& e, const Config& config);
/// The same for messages: numbers without a forced ".0".
[[nodiscard]] std::string value_display(const Entry& e, const Config& config);

/// Checks of one value against its entry; nullopt if allowed, else the reason
/// ("out of range, allowed [-89, 89] deg": check_bounds() with the entry's unit).
[[nodiscard]] std::optional<std::string> check_number(const Entry& e, double x);
[[nodiscard]] std::optional<std::string> check_string(const Entry& e, const std::string& s);

}  // namespace gyrocompass::config::detail
