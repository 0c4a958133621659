#include "gyrocompass/nmea/destination.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "gyrocompass/common/uri.hpp"

namespace gyrocompass::nmea {
namespace {

constexpr std::array<std::uint32_t, 6> kBauds = {4800, 9600, 19200, 38400, 57600, 115200};

[[noreturn]] void fail(std::string_view uri, std::string_view why) {
  throw std::invalid_argument("NMEA destination '" + std::string(uri) + "': " + std::string(why) +
                              " (allowed: udp://HOST:PORT or serial:///dev/ttyX?baud=4800)");
}

template <typename T>
bool parse_uint(std::string_view text, T& value) {
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc{} && end == text.data() + text.size();
}

}  // namespace

Destination parse_destination(std::string_view uri) {
  common::UriParts parts;
  try {
    parts = common::split_uri(uri);
  } catch (const common::UriError& e) {
    fail(uri, e.reason());
  }
  Destination d;
  if (parts.scheme == "udp") {
    if (parts.has_query) fail(uri, "udp:// takes no options");
    const std::string_view rest = parts.path;
    const auto colon = rest.rfind(':');
    if (colon == std::string_view::npos || colon == 0) fail(uri, "needs HOST:PORT");
    std::uint32_t port = 0;
    if (!parse_uint(rest.substr(colon + 1), port) || port == 0 || port > 65535) {
      fail(uri, "port must be 1..65535");
    }
    d.kind = Destination::Kind::kUdp;
    d.host = std::string(rest.substr(0, colon));
    d.port = static_cast<std::uint16_t>(port);
    return d;
  }
  if (parts.scheme == "serial") {
    if (parts.path.empty() || parts.path.front() != '/') fail(uri, "needs an absolute device path");
    d.kind = Destination::Kind::kSerial;
    d.path = std::move(parts.path);
    for (const auto& option : parts.options) {
      if (option.key != "baud") {
        fail(uri, "unknown option '" + option.key + "=" + option.value + "'");
      }
      std::uint32_t baud = 0;
      bool known = parse_uint(option.value, baud);
      known = known && std::find(kBauds.begin(), kBauds.end(), baud) != kBauds.end();
      if (!known) fail(uri, "baud must be 4800, 9600, 19200, 38400, 57600 or 115200");
      d.baud = baud;
    }
    return d;
  }
  fail(uri, "unknown scheme");
}

std::string to_string(const Destination& d) {
  if (d.kind == Destination::Kind::kUdp) return "udp://" + d.host + ":" + std::to_string(d.port);
  return "serial://" + d.path + "?baud=" + std::to_string(d.baud);
}

}  // namespace gyrocompass::nmea
