#include "gyrocompass/nmea/destination.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <stdexcept>
#include <system_error>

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
  Destination d;
  constexpr std::string_view kUdp = "udp://";
  constexpr std::string_view kSerial = "serial://";
  if (uri.starts_with(kUdp)) {
    const std::string_view rest = uri.substr(kUdp.size());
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
  if (uri.starts_with(kSerial)) {
    std::string_view rest = uri.substr(kSerial.size());
    const auto query = rest.find('?');
    std::string_view options;
    if (query != std::string_view::npos) {
      options = rest.substr(query + 1);
      rest = rest.substr(0, query);
    }
    if (rest.empty() || rest.front() != '/') fail(uri, "needs an absolute device path");
    d.kind = Destination::Kind::kSerial;
    d.path = std::string(rest);
    while (!options.empty()) {
      const auto amp = options.find('&');
      const std::string_view option = options.substr(0, amp);
      options = amp == std::string_view::npos ? std::string_view{} : options.substr(amp + 1);
      constexpr std::string_view kBaud = "baud=";
      if (!option.starts_with(kBaud)) fail(uri, "unknown option '" + std::string(option) + "'");
      std::uint32_t baud = 0;
      bool known = parse_uint(option.substr(kBaud.size()), baud);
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
