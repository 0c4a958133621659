#include "gyrocompass/hal/source_uri.hpp"

#include <algorithm>
#include <string>

#include "gyrocompass/hal/source_error.hpp"
#include "text_util.hpp"

namespace gyrocompass::hal {
namespace {

constexpr std::string_view kSeparator = "://";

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

bool valid_scheme(std::string_view scheme) noexcept {
  // RFC 3986: ALPHA *( ALPHA / DIGIT / "+" / "-" / "." )
  for (std::size_t i = 0; i < scheme.size(); ++i) {
    const char c = detail::to_lower_ascii(scheme[i]);
    const bool alpha = c >= 'a' && c <= 'z';
    const bool other = (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.';
    if (!alpha && (i == 0 || !other)) return false;
  }
  return true;
}

}  // namespace

const std::vector<std::string>& SourceUri::known_schemes() {
  static const std::vector<std::string> schemes{"file", "sim", "serial", "can"};
  return schemes;
}

SourceUri parse_source_uri(std::string_view uri) {
  const auto separator = uri.find(kSeparator);
  if (separator == std::string_view::npos) reject(uri, "missing '://'");
  const std::string_view scheme = uri.substr(0, separator);
  if (scheme.empty()) reject(uri, "empty scheme");
  if (!valid_scheme(scheme)) reject(uri, "scheme '" + std::string(scheme) + "' is malformed");

  SourceUri out;
  out.scheme = detail::lower_case(scheme);
  const auto& known = SourceUri::known_schemes();
  if (std::find(known.begin(), known.end(), out.scheme) == known.end()) {
    std::string list;
    for (const auto& name : known) list += (list.empty() ? "" : ", ") + name;
    throw SourceError("unknown source scheme '" + out.scheme + "' in '" + std::string(uri) +
                      "'; known schemes: " + list);
  }

  const std::string_view rest = uri.substr(separator + kSeparator.size());
  const auto question = rest.find('?');
  out.path = percent_decode(uri, rest.substr(0, question));
  if (question != std::string_view::npos) {
    std::string_view query = rest.substr(question + 1);
    while (!query.empty()) {
      const auto amp = query.find('&');
      const std::string_view item = query.substr(0, amp);
      query = amp == std::string_view::npos ? std::string_view{} : query.substr(amp + 1);
      if (item.empty()) reject(uri, "empty option (stray '&')");
      const auto equals = item.find('=');
      if (equals == std::string_view::npos) {
        reject(uri, "option '" + std::string(item) + "' has no '=' (write key=value)");
      }
      if (equals == 0) reject(uri, "option '" + std::string(item) + "' has an empty key");
      const std::string key = detail::lower_case(percent_decode(uri, item.substr(0, equals)));
      if (out.options.count(key) != 0) reject(uri, "duplicate option '" + key + "'");
      out.options.emplace(key, percent_decode(uri, item.substr(equals + 1)));
      if (amp != std::string_view::npos && query.empty()) reject(uri, "empty option (stray '&')");
    }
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
