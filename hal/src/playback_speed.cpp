#include "gyrocompass/hal/playback_speed.hpp"

#include <cstdio>

#include "gyrocompass/hal/source_error.hpp"
#include "text_util.hpp"

namespace gyrocompass::hal {
namespace {

constexpr double kMaxFactor = 1e6;

}  // namespace

PlaybackSpeed parse_playback_speed(std::string_view value, std::string_view key) {
  if (detail::iequals(value, "max")) return PlaybackSpeed::max();
  if (detail::iequals(value, "realtime")) return PlaybackSpeed::realtime();
  const auto factor = detail::parse_double(value);
  if (!factor || *factor <= 0.0 || *factor > kMaxFactor) {
    throw SourceError("invalid value '" + std::string(value) + "' for option '" + std::string(key) +
                      "': expected max, realtime, or a speed-up factor in (0, 1e6] (e.g. 0.5, 10)");
  }
  return PlaybackSpeed{true, *factor};
}

std::string to_string(const PlaybackSpeed& speed) {
  if (!speed.paced) return "max";
  if (speed.factor == 1.0) return "realtime";
  char text[32];
  std::snprintf(text, sizeof text, "%g", speed.factor);
  return text;
}

}  // namespace gyrocompass::hal
