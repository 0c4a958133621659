#pragma once

#include <memory>
#include <string_view>

#include "gyrocompass/hal/imu_source.hpp"
#include "gyrocompass/hal/source_uri.hpp"

namespace gyrocompass::hal {

/// Opens the IMU backend a URI names; the returned source is ready to read.
///
/// `file://<path>` plays back a recording (relative paths are relative to the working
/// directory). Options:
///   format=kvh|csv    default by extension: .csv -> csv, anything else kvh (raw Format A)
///   rate=<Hz>         nominal data rate, (0, 10000], default 1000 (the device =DR)
///   rotfmt=delta|rate gyro fields of a kvh file (device =ROTFMT), default delta; kvh only
///   speed=max|realtime|<factor>  pacing by device time, factor > 0; default max
///
/// `sim://` simulates a static KVH 1750 (see gyrocompass/hal/sim/sim_options.hpp): heading,
///   pitch, roll, lat, height, arw, accel_noise, gyro_bias, accel_bias, seed, duration, rate,
///   rotfmt, speed (default realtime).
///
/// `serial:///dev/ttyUSB0` reads a KVH 1750 on a serial port (docs/serial.md): baud, rate,
///   rotfmt, rotunits, tempunits, setup, bit, reply_ms, clock, overtemp, stall_ms, reopen_ms,
///   backoff_min_ms, backoff_max_ms.
/// `can://can0` reads Format A over SocketCAN (docs/can.md): mapping=fd|seq|float, id, ids, ext,
///   endian, fd, rate, rotfmt, rotunits, tempunits and the same live options as serial.
///
/// Throws SourceError with a message naming the URI part at fault and what is allowed: malformed
/// URI, unknown scheme (lists the known ones), unknown option (lists the allowed ones), bad value
/// (names the key, the value and the range), or "cannot open IMU recording '<path>': <reason>".
[[nodiscard]] std::unique_ptr<ImuSource> open_source(std::string_view uri);

/// Same, for an already parsed URI.
[[nodiscard]] std::unique_ptr<ImuSource> open_source(const SourceUri& uri);

}  // namespace gyrocompass::hal
