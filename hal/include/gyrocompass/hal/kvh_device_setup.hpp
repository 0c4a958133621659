#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "gyrocompass/hal/kvh_bit.hpp"
#include "gyrocompass/hal/rotation_format.hpp"
#include "gyrocompass/hal/rotation_units.hpp"
#include "gyrocompass/hal/serial_port.hpp"
#include "gyrocompass/hal/temperature_units.hpp"

namespace gyrocompass::hal {

/// Output data rates a KVH 1750 can be set to (=DR) [Hz].
inline constexpr std::array<int, 10> kKvhDataRates_hz{1, 5, 10, 25, 50, 100, 250, 500, 750, 1000};

/// "1, 5, 10, 25, 50, 100, 250, 500, 750, 1000".
[[nodiscard]] std::string kvh_data_rates_text();
/// True if `rate_hz` is one of kKvhDataRates_hz.
[[nodiscard]] bool is_kvh_data_rate(double rate_hz) noexcept;

/// What to do on the port before streaming starts.
struct KvhSetupRequest {
  /// Set =DR, =ROTFMT, =ROTUNITS, =TEMPUNITS to the values below.
  bool configure = false;
  double rate_hz = 1000.0;  ///< =DR, one of kKvhDataRates_hz (checked when configure)
  RotationFormat rotation = RotationFormat::kDelta;                 ///< =ROTFMT
  RotationUnits rotation_units = RotationUnits::kRad;               ///< =ROTUNITS
  TemperatureUnits temperature_units = TemperatureUnits::kCelsius;  ///< =TEMPUNITS
  bool query_bit = false;  ///< send ?BIT (in config mode) and decode the reply
  std::chrono::milliseconds reply_timeout{1000};  ///< per reply [ms], > 0
  /// Format A messages dropped after =CONFIG,0 when configure (the device marks the messages
  /// after a DR/ROTFMT/TEMPUNITS change invalid).
  int discard_frames = 2;
};

/// What the setup found.
struct KvhSetupResult {
  KvhBitReport bit;                    ///< queried = true if ?BIT was sent
  std::vector<std::uint8_t> leftover;  ///< stream bytes after the discarded messages
  int frames_discarded = 0;            ///< Format A messages dropped after =CONFIG,0
};

/// The ASCII command exchange with a KVH 1750 (docs/serial.md): `=CONFIG,1` (binary output
/// stops; the echo "CONFIG,1" is searched for in the stream), then, if asked, each setting
/// command with its echo checked (the reply is the command without '='), `?BIT` decoded, and
/// `=CONFIG,0` (no reply); after a configuration change the next `discard_frames` Format A
/// messages are dropped. Commands end with CR LF.
/// Does nothing when neither configure nor query_bit is set.
/// Throws SourceError naming the command and the port: no reply within reply_timeout, the
/// device answered "INVALID,<echo>", a BIT reply with a bad checksum, a rate not in
/// kKvhDataRates_hz, a write/read failure, or no Format A output after =CONFIG,0.
[[nodiscard]] KvhSetupResult run_kvh_setup(SerialPort& port, const KvhSetupRequest& request);

}  // namespace gyrocompass::hal
