#pragma once

#include <array>
#include <string_view>

#include "gyrocompass/hal/kvh_stream_source.hpp"
#include "gyrocompass/hal/reconnecting_channel.hpp"
#include "gyrocompass/hal/source_uri.hpp"

namespace gyrocompass::hal {

/// Options every live device URI (serial://, can://) shares.
struct LiveSourceOptions {
  KvhStreamOptions stream;     ///< clock (measure_rate), overtemp; speed is always max
  ReconnectOptions reconnect;  ///< stall_ms, reopen_ms, backoff_min_ms, backoff_max_ms
};

/// The URI keys parse_live_source_options() reads.
inline constexpr std::array<std::string_view, 6> kLiveOptionKeys{
    "clock", "overtemp", "stall_ms", "reopen_ms", "backoff_min_ms", "backoff_max_ms"};

/// Reads from `uri`:
///   clock=measured|nominal   measured (default): rate from arrival times; nominal: declared rate
///   overtemp=<degC>          over-temperature limit, [-40, 150], default 75
///   stall_ms=<ms>            no bytes this long -> state stalled; [0, 600000], 0 = off;
///                            default max(200, 10 frame periods of `rate_hz`)
///   reopen_ms=<ms>           no bytes this long -> reopen; [0, 600000], 0 = never;
///                            default max(2000, 10 x stall_ms)
///   backoff_min_ms=<ms>      first retry delay, [1, 60000], default 100
///   backoff_max_ms=<ms>      retry delay cap, [backoff_min_ms, 600000], default 5000
/// Throws SourceError naming the key, the value and the allowed range.
[[nodiscard]] LiveSourceOptions parse_live_source_options(const SourceUri& uri, double rate_hz);

}  // namespace gyrocompass::hal
