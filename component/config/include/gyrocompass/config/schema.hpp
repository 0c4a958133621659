#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gyrocompass::config {

/// One key of the YAML configuration schema. The same table drives parsing, validation,
/// default_config_yaml() and the table in docs/configuration.md.
struct KeyInfo {
  std::string key;            ///< dotted YAML path, e.g. "position.latitude_deg"
  std::string type;           ///< "string", "number", "integer" or "list of 3 numbers"
  std::string default_value;  ///< the default as YAML text, e.g. "49.0"
  std::string range;          ///< allowed values, e.g. "[-89, 89]", "(0, 10]", "each in [-1, 1]"
  std::string unit;           ///< unit of the value, "" when dimensionless
  std::string description;    ///< what the key means
};

/// Every key, in file order.
[[nodiscard]] std::vector<KeyInfo> schema();

/// The schema as a Markdown table (key, type, default, range, unit, meaning), as embedded in
/// docs/configuration.md.
[[nodiscard]] std::string schema_markdown();

/// An allowed interval of the schema: of a number, an integer, each element of a vector, or a
/// string's length. Other files that carry values of config keys (the calibration file's
/// biases) check them with key_bounds() and check_bounds(), so each bound is written once.
struct Bounds {
  double min = 0.0;
  double max = 0.0;
  bool min_open = false;  ///< (min, ...: min itself not allowed
  bool max_open = false;  ///< ..., max): max itself not allowed
};

/// The bounds of a number, integer or vector key, e.g. key_bounds("bias.gyro_rad_s") =
/// [-0.01, 0.01] (for a vector: of each element).
/// @throws std::invalid_argument for a key not in the schema or not of those kinds.
[[nodiscard]] Bounds key_bounds(std::string_view key);

/// "[-89, 89]", "(0, 10]" (the interval only).
[[nodiscard]] std::string bounds_text(const Bounds& bounds);

/// nullopt if `x` is inside `bounds` (never for NaN), else the reason as the configuration's
/// messages give it: "out of range, allowed [-89, 89]", followed by " <unit>" if `unit` is set.
[[nodiscard]] std::optional<std::string> check_bounds(const Bounds& bounds, double x,
                                                      std::string_view unit = {});

}  // namespace gyrocompass::config
