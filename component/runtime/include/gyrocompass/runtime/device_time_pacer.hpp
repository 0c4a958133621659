#pragma once

#include <cstdint>

namespace gyrocompass::runtime {

/// Decides when a periodic publication is due, on the DEVICE timeline, so that file playback at
/// any speed publishes the same samples. Due instants are the multiples of the period
/// (0, P, 2P, ...): the first sample is due, then the first sample at or after the next
/// multiple; a gap in the data skips the missed instants instead of bursting.
class DeviceTimePacer {
 public:
  /// @param rate_hz publication rate [Hz], > 0
  explicit DeviceTimePacer(double rate_hz) noexcept;

  /// True when a publication is due at device time `t_ns` (and arms the next instant).
  [[nodiscard]] bool due(std::int64_t t_ns) noexcept;
  [[nodiscard]] std::int64_t period_ns() const noexcept { return period_ns_; }

 private:
  std::int64_t period_ns_;
  bool started_ = false;
  std::int64_t next_ns_ = 0;
};

}  // namespace gyrocompass::runtime
