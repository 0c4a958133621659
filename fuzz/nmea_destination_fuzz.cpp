// Fuzzes the NMEA destination parser (nmea.destination, `run --nmea`): any text either parses
// to a Destination whose normalised URI parses to the same Destination, or throws
// std::invalid_argument with a message; nothing else escapes, nothing reads out of bounds.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

#include "gyrocompass/nmea/destination.hpp"

namespace nmea = gyrocompass::nmea;

namespace {
bool same(const nmea::Destination& a, const nmea::Destination& b) {
  return a.kind == b.kind && a.host == b.host && a.port == b.port && a.path == b.path &&
         a.baud == b.baud;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  nmea::Destination d;
  try {
    d = nmea::parse_destination(text);
  } catch (const std::invalid_argument& e) {
    if (std::string_view(e.what()).empty()) std::abort();
    return 0;
  }
  if (d.kind == nmea::Destination::Kind::kUdp && (d.port == 0 || d.host.empty())) std::abort();
  if (d.kind == nmea::Destination::Kind::kSerial && d.path.empty()) std::abort();
  if (!same(nmea::parse_destination(nmea::to_string(d)), d)) std::abort();
  return 0;
}
