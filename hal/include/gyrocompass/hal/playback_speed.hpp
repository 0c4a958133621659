#pragma once

#include <string>
#include <string_view>

namespace gyrocompass::hal {

/// How fast a source delivers samples relative to their device time stamps (option `speed=`).
struct PlaybackSpeed {
  /// false: as fast as the consumer reads ("max"); true: paced by the device time line.
  bool paced = false;
  /// Wall-clock speed-up when paced: 1 = real time, 10 = ten times faster, 0.5 = half speed.
  /// Range (0, 1e6].
  double factor = 1.0;

  /// "max": no pacing.
  [[nodiscard]] static constexpr PlaybackSpeed max() noexcept { return {false, 1.0}; }
  /// "realtime": factor 1.
  [[nodiscard]] static constexpr PlaybackSpeed realtime() noexcept { return {true, 1.0}; }

  /// Field-wise equality.
  friend bool operator==(const PlaybackSpeed&, const PlaybackSpeed&) = default;
};

/// Parses `max`, `realtime` or a factor > 0 (e.g. `0.5`, `10`; case-insensitive keywords).
/// Throws SourceError naming the value and the allowed forms; `key` is the option name used in
/// the message.
[[nodiscard]] PlaybackSpeed parse_playback_speed(std::string_view value,
                                                 std::string_view key = "speed");

/// "max", "realtime" or the factor (e.g. "0.5").
[[nodiscard]] std::string to_string(const PlaybackSpeed& speed);

}  // namespace gyrocompass::hal
