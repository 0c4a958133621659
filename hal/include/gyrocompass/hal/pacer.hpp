#pragma once

#include <chrono>
#include <cstdint>
#include <optional>

#include "gyrocompass/hal/playback_speed.hpp"

namespace gyrocompass::hal {

/// Maps sample device time to wall time: the first sample is due when it is first asked for;
/// a sample at t_ns is due (t_ns - t0_ns) / factor after it. With PlaybackSpeed::max() every
/// sample is due immediately. Not thread-safe.
class Pacer {
 public:
  using Clock = std::chrono::steady_clock;  ///< monotonic wall clock

  /// Paces by `speed` (max: never waits).
  explicit Pacer(PlaybackSpeed speed = PlaybackSpeed::max()) noexcept : speed_(speed) {}

  /// Wall time at which the sample stamped `t_ns` [ns] is due; the first call anchors the time
  /// line at (`t_ns`, `now`). Pure apart from the anchoring: tests pass their own `now`.
  [[nodiscard]] Clock::time_point due(std::int64_t t_ns, Clock::time_point now) noexcept;

  /// Sleeps until the sample stamped `t_ns` is due, but not past `deadline`.
  /// Returns true if the sample is due now, false if the deadline came first.
  [[nodiscard]] bool wait(std::int64_t t_ns, Clock::time_point deadline) noexcept;

  /// now + `timeout`, with a negative timeout taken as 0 and a huge one (e.g.
  /// milliseconds::max() for "forever") clamped to about a year instead of overflowing.
  [[nodiscard]] static Clock::time_point deadline_after(std::chrono::milliseconds timeout) noexcept;

  /// Forgets the anchor: the next sample is due at once and re-anchors the time line.
  void reset() noexcept { anchor_.reset(); }

  /// The speed given at construction.
  [[nodiscard]] const PlaybackSpeed& speed() const noexcept { return speed_; }

 private:
  struct Anchor {
    std::int64_t t0_ns;
    Clock::time_point wall0;
  };
  PlaybackSpeed speed_;
  std::optional<Anchor> anchor_;
};

}  // namespace gyrocompass::hal
