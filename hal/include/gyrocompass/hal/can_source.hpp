#pragma once

#include <memory>

#include "gyrocompass/hal/can_channel.hpp"
#include "gyrocompass/hal/imu_source.hpp"
#include "gyrocompass/hal/kvh_decoder.hpp"
#include "gyrocompass/hal/live_source_options.hpp"
#include "gyrocompass/hal/source_uri.hpp"

namespace gyrocompass::hal {

/// Everything a `can://` URI sets (see docs/can.md).
struct CanSourceOptions {
  CanChannelOptions channel;  ///< interface, mapping, identifiers, CAN FD
  KvhDecoderConfig decoder;   ///< rate (all), rotfmt/rotunits/tempunits (fd/seq only)
  LiveSourceOptions live;     ///< clock, overtemp, stall/reopen/backoff
};

/// `can://IFACE?mapping=fd|seq|float&id=&ids=&ext=&endian=&fd=&rate=&rotfmt=&rotunits=&tempunits=`
/// plus the live options (kLiveOptionKeys). Identifiers are decimal or 0x-hex, <= 0x7FF (or
/// <= 0x1FFFFFFF with ext=1). The float dialect always decodes as rate [rad/s] and 0.01 degC,
/// so rotfmt/rotunits/tempunits are rejected with it; mapping=fd needs fd=1 (its default).
/// Throws SourceError naming the key, the value and what is allowed.
[[nodiscard]] CanSourceOptions can_options_from_uri(const SourceUri& uri);

/// Opens the CAN_RAW socket, wraps it in a ReconnectingChannel and a KvhStreamSource. Throws
/// SourceError if the interface cannot be opened.
[[nodiscard]] std::unique_ptr<ImuSource> open_can_source(const CanSourceOptions& options);

/// Same over an already open descriptor delivering can_frame/canfd_frame records (tests,
/// bridges); `reopen` gives the next descriptor after a fault (return -1 when there is none).
[[nodiscard]] std::unique_ptr<ImuSource> open_can_source(const CanSourceOptions& options, int fd,
                                                         std::function<int()> reopen);

}  // namespace gyrocompass::hal
