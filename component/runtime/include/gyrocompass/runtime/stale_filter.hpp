#pragma once

#include <chrono>
#include <cstdint>

namespace gyrocompass::runtime {

/// A reader-side guard against stale samples: drops a sample whose source timestamp is older
/// than `max_age` on the reader's wall clock.
///
/// Why it exists: Cyclone DDS 0.10.2 counts a reader's LIFESPAN from *reception*, not from the
/// source timestamp (measured: a sample written with a source time 2 s old and a 500 ms lifespan
/// is delivered). A Heading that waited in a slow tether's queue, or was repaired late, therefore
/// arrives with its whole lifespan left. Topside readers that must never show stale data put
/// this filter after `take` (docs/qos.md, "Stale samples on a queueing link").
///
/// It compares two machines' wall clocks, so both ends must be in step (chrony/NTP over the
/// tether). A sample stamped more than `max_age` in the future is still accepted (its age cannot
/// be judged) but counted in `from_future()`: a non-zero count means the clocks are apart.
/// `max_age` 0 turns the filter off (everything accepted, nothing counted as dropped).
class StaleFilter {
 public:
  explicit StaleFilter(std::chrono::nanoseconds max_age) noexcept : max_age_ns_(max_age.count()) {}

  /// True when the sample is to be used. `source_stamp_ns`, `now_wall_ns`: ns since the epoch.
  bool accept(std::int64_t source_stamp_ns, std::int64_t now_wall_ns) noexcept;

  [[nodiscard]] bool enabled() const noexcept { return max_age_ns_ > 0; }
  [[nodiscard]] std::uint64_t accepted() const noexcept { return accepted_; }
  [[nodiscard]] std::uint64_t dropped() const noexcept { return dropped_; }
  [[nodiscard]] std::uint64_t from_future() const noexcept { return from_future_; }
  /// Age of the oldest sample dropped [ns]; 0 when none was.
  [[nodiscard]] std::int64_t oldest_dropped_age_ns() const noexcept { return oldest_dropped_ns_; }

 private:
  std::int64_t max_age_ns_;
  std::uint64_t accepted_ = 0;
  std::uint64_t dropped_ = 0;
  std::uint64_t from_future_ = 0;
  std::int64_t oldest_dropped_ns_ = 0;
};

}  // namespace gyrocompass::runtime
