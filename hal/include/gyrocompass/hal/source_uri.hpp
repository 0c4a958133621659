#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace gyrocompass::hal {

/// A parsed source URI: `scheme://path?key=value&key=value`.
/// Everything after "://" up to the first '?' is the path, verbatim apart from percent-decoding:
/// `file://relative/dir/run.kvh` gives "relative/dir/run.kvh", `file:///data/run1.kvh` gives
/// "/data/run1.kvh". Examples: `file:///data/run1.kvh?rate=1000&speed=max`,
/// `sim://?heading=45&seed=3`.
struct SourceUri {
  std::string scheme;                          ///< lower-case, e.g. "file", "sim"
  std::string path;                            ///< "/data/run1.kvh"; empty for sim://
  std::map<std::string, std::string> options;  ///< query options, keys lower-case

  /// Schemes open_source() understands, in the order listed in error messages: file, sim, serial,
  /// can.
  static const std::vector<std::string>& known_schemes();
};

/// Pure parser. Throws SourceError for a malformed URI (no "://", empty scheme, empty or
/// duplicate key, a key without '=', a bad percent-escape, an empty file:// path, a path on
/// sim://) or an unknown scheme; the message quotes the URI, and for an unknown scheme lists the
/// known ones: "unknown source scheme 'xyz' in 'xyz://a'; known schemes: file, sim, serial, can".
/// Percent-escapes (%20) in path, keys and values are decoded (after splitting on '&' and '=').
/// Option values are validated by the backend, not here.
[[nodiscard]] SourceUri parse_source_uri(std::string_view uri);

}  // namespace gyrocompass::hal
