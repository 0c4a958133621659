#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "gyrocompass/hal/imu_source.hpp"
#include "gyrocompass/hal/kvh_decoder.hpp"
#include "gyrocompass/hal/live_source_options.hpp"
#include "gyrocompass/hal/source_uri.hpp"

namespace gyrocompass::hal {

/// Baud rates a KVH 1750 can be set to (=BAUD), slowest first; the default is the last.
inline constexpr std::array<std::uint32_t, 8> kKvhBaudRates{9600,   19200,  38400,  57600,
                                                            115200, 230400, 460800, 921600};
inline constexpr std::uint32_t kDefaultBaud = 921600;

/// "9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600".
[[nodiscard]] std::string kvh_baud_rates_text();

/// Everything a `serial://` URI sets (see docs/serial.md).
struct SerialSourceOptions {
  std::string path;                   ///< device node, e.g. /dev/ttyUSB0
  std::uint32_t baud = kDefaultBaud;  ///< one of kKvhBaudRates
  KvhDecoderConfig decoder;           ///< rate, rotfmt, rotunits, tempunits the device sends
  bool setup = false;                 ///< configure the device to `decoder` at open
  bool query_bit = false;             ///< ?BIT at open
  std::chrono::milliseconds reply_timeout{1000};  ///< per command reply [ms]
  LiveSourceOptions live;                         ///< clock, overtemp, stall/reopen/backoff
};

/// The keys of a serial:// URI: baud, rate, rotfmt, rotunits, tempunits, setup, bit, reply_ms,
/// and the live options (kLiveOptionKeys).
/// Throws SourceError: empty path, unknown key (lists the allowed ones), a value out of range
/// (names key, value and range), a baud rate the device lacks (lists them), a rate the baud rate
/// cannot carry (36 bytes x 10 bits x rate > baud), or with setup=1 a rate =DR cannot set.
[[nodiscard]] SerialSourceOptions serial_options_from_uri(const SourceUri& uri);

/// Opens the port (and runs the setup), wraps it in a ReconnectingChannel (reopens do not repeat
/// the setup) and a KvhStreamSource. Throws SourceError if `options.baud` is not one of
/// kKvhBaudRates ("baud rate 4800 for serial port '/dev/ttyUSB0' is not one the KVH 1750
/// supports; allowed: 9600, ..."), the port cannot be opened or the setup fails.
[[nodiscard]] std::unique_ptr<ImuSource> open_serial_source(const SerialSourceOptions& options);

}  // namespace gyrocompass::hal
