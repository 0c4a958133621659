#include "gyrocompass/hal/source_uri.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "gyrocompass/common/uri.hpp"
#include "gyrocompass/hal/source_error.hpp"
#include "text_util.hpp"

namespace gyrocompass::hal {
namespace {

[[noreturn]] void reject(std::string_view uri, const std::string& what) {
  throw SourceError("invalid source URI '" + std::string(uri) + "': " + what +
                    " (expected scheme://path?key=value&key=value, e.g. file:///data/run1.kvh or "
                    "sim://?heading=45)");
}

int hex_value(char c) noexcept {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string percent_decode(std::string_view uri, std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') {
      out += text[i];
      continue;
    }
    const int high = i + 1 < text.size() ? hex_value(text[i + 1]) : -1;
    const int low = i + 2 < text.size() ? hex_value(text[i + 2]) : -1;
    if (high < 0 || low < 0) {
      reject(uri, "bad percent-escape '" + std::string(text.substr(i, 3)) +
                      "' (use %XX with two hex digits)");
    }
    out += static_cast<char>(high * 16 + low);
    i += 2;
  }
  return out;
}

}  // namespace

const std::vector<std::string>& SourceUri::known_schemes() {
  static const std::vector<std::string> schemes{"file", "sim", "serial", "can"};
  return schemes;
}

SourceUri parse_source_uri(std::string_view uri) {
  common::UriParts parts;
  try {
    parts = common::split_uri(uri);
  } catch (const common::UriError& e) {
    reject(uri, e.reason());
  }

  SourceUri out;
  out.scheme = std::move(parts.scheme);
  const auto& known = SourceUri::known_schemes();
  if (std::find(known.begin(), known.end(), out.scheme) == known.end()) {
    std::string list;
    for (const auto& name : known) list += (list.empty() ? "" : ", ") + name;
    throw SourceError("unknown source scheme '" + out.scheme + "' in '" + std::string(uri) +
                      "'; known schemes: " + list);
  }

  out.path = percent_decode(uri, parts.path);
  for (const auto& option : parts.options) {
    const std::string key = detail::lower_case(percent_decode(uri, option.key));
    if (out.options.count(key) != 0) reject(uri, "duplicate option '" + key + "'");
    out.options.emplace(key, percent_decode(uri, option.value));
  }

  if (out.scheme == "file" && out.path.empty()) {
    reject(uri, "empty file path (write file:///abs/path.kvh or file://relative/path.kvh)");
  }
  if (out.scheme == "sim" && !out.path.empty()) {
    reject(uri, "sim:// takes no path, got '" + out.path +
                    "' (put settings in the query, e.g. sim://?heading=45)");
  }
  return out;
}

}  // namespace gyrocompass::hal
