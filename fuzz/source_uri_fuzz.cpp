// Fuzzes the URI parser and the option parsers behind it (serial://, can://, live options):
// any text either parses or throws SourceError; nothing else escapes, nothing reads out of
// bounds; a parsed URI printed back (percent-encoding what needs it) parses to the same
// scheme, path and options. Opening devices is not fuzzed (no I/O here).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "gyrocompass/hal/can_source.hpp"
#include "gyrocompass/hal/serial_source.hpp"
#include "gyrocompass/hal/source_error.hpp"
#include "gyrocompass/hal/source_uri.hpp"

namespace hal = gyrocompass::hal;

namespace {

/// Percent-encodes every byte but unreserved ones ('/' too in a path).
std::string encode(const std::string& text, bool path) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '-' || c == '.' || c == '_' || c == '~' || (path && c == '/');
    if (plain) {
      out += ch;
    } else {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return out;
}

/// The URI as text: scheme://path?key=value&...
std::string print(const hal::SourceUri& uri) {
  std::string out = uri.scheme + "://" + encode(uri.path, true);
  char separator = '?';
  for (const auto& [key, value] : uri.options) {
    out += separator;
    out += encode(key, false) + "=" + encode(value, false);
    separator = '&';
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const hal::SourceUri uri = hal::parse_source_uri(text);
    if (uri.scheme.empty()) std::abort();
    // Round trip: print, parse again, the same URI (a throw here escapes as a finding).
    const std::string printed = print(uri);
    const hal::SourceUri again = [&] {
      try {
        return hal::parse_source_uri(printed);
      } catch (const hal::SourceError&) {
        std::abort();
      }
    }();
    if (again.scheme != uri.scheme || again.path != uri.path || again.options != uri.options)
      std::abort();
    if (uri.scheme == "serial") (void)hal::serial_options_from_uri(uri);
    if (uri.scheme == "can") (void)hal::can_options_from_uri(uri);
    // Every scheme's options through both parsers, to reach more of their code.
    hal::SourceUri as_serial = uri;
    as_serial.scheme = "serial";
    try {
      (void)hal::serial_options_from_uri(as_serial);
    } catch (const hal::SourceError&) {
    }
    hal::SourceUri as_can = uri;
    as_can.scheme = "can";
    (void)hal::can_options_from_uri(as_can);
  } catch (const hal::SourceError& e) {
    if (std::string_view(e.what()).empty()) std::abort();
  }
  return 0;
}
