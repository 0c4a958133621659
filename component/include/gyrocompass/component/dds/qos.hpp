#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <string>

namespace gyrocompass::component::dds {

/// Owning dds_qos_t with fluent setters for the policies gyrocompass uses. A default Qos sets
/// nothing (Cyclone's defaults apply). Copyable (dds_copy_qos) and movable.
class Qos {
 public:
  Qos();
  ~Qos();
  Qos(const Qos& other);
  Qos& operator=(const Qos& other);
  Qos(Qos&& other) noexcept;
  Qos& operator=(Qos&& other) noexcept;

  /// RELIABLE; a write blocks at most `max_blocking_time` when resources are full (0 = never).
  Qos& reliable(std::chrono::nanoseconds max_blocking_time);
  Qos& best_effort();
  /// KEEP_LAST history of `depth` samples per instance, depth >= 1.
  Qos& keep_last(std::int32_t depth);
  Qos& keep_all();
  Qos& volatile_durability();
  /// TRANSIENT_LOCAL: the writer keeps its latest samples for late-joining readers; the
  /// durability-service history is set to KEEP_LAST `depth` to match.
  Qos& transient_local(std::int32_t depth = 1);

  /// DEADLINE: a writer offers, a reader requests, at least one sample per instance per `period`.
  Qos& deadline(std::chrono::nanoseconds period);
  /// LIFESPAN: a sample older than `duration` is neither resent nor delivered.
  Qos& lifespan(std::chrono::nanoseconds duration);
  /// LIVELINESS AUTOMATIC: the middleware asserts the writer alive; `lease` is how long a reader
  /// waits without it before declaring the writer dead.
  Qos& liveliness_automatic(std::chrono::nanoseconds lease);
  /// OWNERSHIP SHARED (every writer of an instance is delivered).
  Qos& shared_ownership();
  /// OWNERSHIP EXCLUSIVE: a reader gets an instance from its strongest live writer only.
  /// `strength` is a writer-side setting (readers ignore it).
  Qos& exclusive_ownership(std::int32_t strength = 0);
  /// PARTITION: one partition name (readers and writers match when their partitions overlap).
  Qos& partition(const std::string& name);

  [[nodiscard]] const dds_qos_t* get() const noexcept { return qos_; }

 private:
  dds_qos_t* qos_;
};

/// Nanoseconds as a dds_duration_t.
[[nodiscard]] constexpr dds_duration_t to_duration(std::chrono::nanoseconds d) noexcept {
  return static_cast<dds_duration_t>(d.count());
}

}  // namespace gyrocompass::component::dds
