#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace gyrocompass::hal {

/// A parsed source URI: `scheme://path?key=value&key=value`.
/// Examples: `file:///data/run1.kvh?rate=1000&speed=max`, `sim://?heading=45&seed=3`.
struct SourceUri {
  std::string scheme;                          ///< lower-case, e.g. "file", "sim"
  std::string path;                            ///< "/data/run1.kvh"; empty for sim://
  std::map<std::string, std::string> options;  ///< query options, keys lower-case

  /// Schemes open_source() understands, in the order listed in error messages.
  static const std::vector<std::string>& known_schemes();
};

/// Pure parser. Throws SourceError for a malformed URI (no "://", empty or duplicate key, a key
/// without '=') or an unknown scheme; the message quotes the URI and lists the known schemes.
/// Percent-escapes (%20) in path and values are decoded.
[[nodiscard]] SourceUri parse_source_uri(std::string_view uri);

}  // namespace gyrocompass::hal
