#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace gyrocompass::nmea {

/// Where NMEA sentences go, parsed from one URI:
///   udp://HOST:PORT                      one datagram per sentence (HOST: name or IPv4 address)
///   serial:///dev/ttyX[?baud=4800]       raw 8N1; baud 4800 (NMEA 0183 default), 9600, 19200,
///                                        38400, 57600 or 115200
/// split by common::split_uri (the scheme in any case; udp:// takes no query).
struct Destination {
  enum class Kind : std::uint8_t { kUdp, kSerial };
  Kind kind = Kind::kUdp;
  std::string host;           ///< kUdp
  std::uint16_t port = 0;     ///< kUdp, 1..65535
  std::string path;           ///< kSerial: device path
  std::uint32_t baud = 4800;  ///< kSerial
};

/// @throws std::invalid_argument naming the URI and what is allowed.
[[nodiscard]] Destination parse_destination(std::string_view uri);

/// The URI again, normalised ("udp://127.0.0.1:10110", "serial:///dev/ttyS0?baud=4800").
[[nodiscard]] std::string to_string(const Destination& destination);

}  // namespace gyrocompass::nmea
