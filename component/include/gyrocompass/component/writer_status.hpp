#pragma once

#include <dds/dds.h>

#include <atomic>
#include <cstdint>

namespace gyrocompass::component {

/// A snapshot of one writer's status events (or a sum over writers).
struct WriterStatusCounts {
  std::uint32_t matched_readers = 0;           ///< readers matched now
  std::uint64_t reader_matches = 0;            ///< readers matched since start (total_count)
  std::uint64_t incompatible_qos = 0;          ///< readers refused for an incompatible QoS request
  std::uint32_t last_incompatible_policy = 0;  ///< DDS QoS policy id of the last refusal, 0 = none
  std::uint64_t deadlines_missed = 0;  ///< offered deadline missed (per instance and period)
  std::uint64_t liveliness_lost = 0;   ///< times the writer's liveliness lapsed

  /// Sum of counts; last_incompatible_policy of `other` when it has one.
  WriterStatusCounts& operator+=(const WriterStatusCounts& other) noexcept;
};

/// Status of every writer of the Publisher.
struct PublisherStatus {
  WriterStatusCounts heading;
  WriterStatusCounts attitude;
  WriterStatusCounts health;
  WriterStatusCounts imu_sample;  ///< zeros when ImuSample is off
  [[nodiscard]] WriterStatusCounts total() const noexcept;
};

/// "DEADLINE", "OWNERSHIP", ... for a dds_qos_policy_id_t value; "none" for 0, "unknown" else.
[[nodiscard]] const char* dds_qos_policy_name(std::uint32_t policy_id) noexcept;

/// The listener of one writer: publication matched, offered incompatible QoS, offered deadline
/// missed, liveliness lost. Cyclone calls it on its own threads; the callbacks only store into
/// atomics (never block, never allocate, never log). The loop reads counts() and logs changes.
/// Pass listener() to dds_create_writer; the WriterStatus must outlive the writer (declare it
/// before the writer). Not copyable or movable: the listener holds `this`.
class WriterStatus {
 public:
  WriterStatus();
  ~WriterStatus();
  WriterStatus(const WriterStatus&) = delete;
  WriterStatus& operator=(const WriterStatus&) = delete;
  WriterStatus(WriterStatus&&) = delete;
  WriterStatus& operator=(WriterStatus&&) = delete;

  [[nodiscard]] const dds_listener_t* listener() const noexcept { return listener_; }
  [[nodiscard]] WriterStatusCounts counts() const noexcept;

 private:
  static void on_publication_matched(dds_entity_t writer, dds_publication_matched_status_t status,
                                     void* self);
  static void on_offered_incompatible_qos(dds_entity_t writer,
                                          dds_offered_incompatible_qos_status_t status, void* self);
  static void on_offered_deadline_missed(dds_entity_t writer,
                                         dds_offered_deadline_missed_status_t status, void* self);
  static void on_liveliness_lost(dds_entity_t writer, dds_liveliness_lost_status_t status,
                                 void* self);

  dds_listener_t* listener_;
  std::atomic<std::uint32_t> matched_readers_{0};
  std::atomic<std::uint64_t> reader_matches_{0};
  std::atomic<std::uint64_t> incompatible_qos_{0};
  std::atomic<std::uint32_t> last_incompatible_policy_{0};
  std::atomic<std::uint64_t> deadlines_missed_{0};
  std::atomic<std::uint64_t> liveliness_lost_{0};
};

}  // namespace gyrocompass::component
