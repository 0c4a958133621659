// Fuzzes the URI parser and the option parsers behind it (serial://, can://, live options):
// any text either parses or throws SourceError; nothing else escapes, nothing reads out of
// bounds. Opening devices is not fuzzed (no I/O here).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "gyrocompass/hal/can_source.hpp"
#include "gyrocompass/hal/serial_source.hpp"
#include "gyrocompass/hal/source_error.hpp"
#include "gyrocompass/hal/source_uri.hpp"

namespace hal = gyrocompass::hal;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const hal::SourceUri uri = hal::parse_source_uri(text);
    if (uri.scheme.empty()) std::abort();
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
