#pragma once

#include <string>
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

}  // namespace gyrocompass::config
