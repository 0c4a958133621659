#pragma once

#include <cstdint>

namespace gyrocompass::runtime {

/// Host wall clock now [ns since the POSIX epoch] (std::chrono::system_clock).
[[nodiscard]] std::int64_t wall_clock_ns() noexcept;

/// Maps device time to the host wall clock: stamp = host wall clock at the first sample +
/// (t_ns - t_ns of the first sample). Host arrival jitter of later samples never reaches the
/// stamp; the device clock's drift against the host is not corrected (a later issue smooths
/// the offset).
class StampClock {
 public:
  /// Anchors the mapping at the first sample: `first_t_ns` (device) arrived at `host_now_ns`.
  void anchor(std::int64_t first_t_ns, std::int64_t host_now_ns) noexcept;
  [[nodiscard]] bool anchored() const noexcept { return anchored_; }
  /// Host wall clock [ns since the POSIX epoch] for device time `t_ns`; requires anchored().
  [[nodiscard]] std::int64_t host_ns(std::int64_t t_ns) const noexcept;
  /// The inverse: device time for host wall clock `host_ns` (the stamp of an aiding input);
  /// requires anchored().
  [[nodiscard]] std::int64_t device_ns(std::int64_t host_ns) const noexcept;

 private:
  bool anchored_ = false;
  std::int64_t offset_ns_ = 0;  // host_ns - t_ns
};

}  // namespace gyrocompass::runtime
