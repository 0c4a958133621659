#include "gyrocompass/component/writer_status.hpp"

#include <new>

namespace gyrocompass::component {

namespace {
constexpr auto kRelaxed = std::memory_order_relaxed;
}  // namespace

WriterStatusCounts& WriterStatusCounts::operator+=(const WriterStatusCounts& other) noexcept {
  matched_readers += other.matched_readers;
  reader_matches += other.reader_matches;
  incompatible_qos += other.incompatible_qos;
  if (other.last_incompatible_policy != 0)
    last_incompatible_policy = other.last_incompatible_policy;
  deadlines_missed += other.deadlines_missed;
  liveliness_lost += other.liveliness_lost;
  return *this;
}

WriterStatusCounts PublisherStatus::total() const noexcept {
  WriterStatusCounts sum = heading;
  sum += attitude;
  sum += health;
  sum += imu_sample;
  return sum;
}

const char* dds_qos_policy_name(std::uint32_t policy_id) noexcept {
  switch (policy_id) {
    case DDS_INVALID_QOS_POLICY_ID:
      return "none";
    case DDS_DURABILITY_QOS_POLICY_ID:
      return "DURABILITY";
    case DDS_PRESENTATION_QOS_POLICY_ID:
      return "PRESENTATION";
    case DDS_DEADLINE_QOS_POLICY_ID:
      return "DEADLINE";
    case DDS_LATENCYBUDGET_QOS_POLICY_ID:
      return "LATENCY_BUDGET";
    case DDS_OWNERSHIP_QOS_POLICY_ID:
      return "OWNERSHIP";
    case DDS_LIVELINESS_QOS_POLICY_ID:
      return "LIVELINESS";
    case DDS_PARTITION_QOS_POLICY_ID:
      return "PARTITION";
    case DDS_RELIABILITY_QOS_POLICY_ID:
      return "RELIABILITY";
    case DDS_DESTINATIONORDER_QOS_POLICY_ID:
      return "DESTINATION_ORDER";
    case DDS_DATA_REPRESENTATION_QOS_POLICY_ID:
      return "DATA_REPRESENTATION";
    case DDS_TYPE_CONSISTENCY_ENFORCEMENT_QOS_POLICY_ID:
      return "TYPE_CONSISTENCY";
    default:
      return "unknown";
  }
}

WriterStatus::WriterStatus() : listener_(dds_create_listener(this)) {
  if (listener_ == nullptr) throw std::bad_alloc();
  dds_lset_publication_matched(listener_, &WriterStatus::on_publication_matched);
  dds_lset_offered_incompatible_qos(listener_, &WriterStatus::on_offered_incompatible_qos);
  dds_lset_offered_deadline_missed(listener_, &WriterStatus::on_offered_deadline_missed);
  dds_lset_liveliness_lost(listener_, &WriterStatus::on_liveliness_lost);
}

WriterStatus::~WriterStatus() { dds_delete_listener(listener_); }

WriterStatusCounts WriterStatus::counts() const noexcept {
  return {.matched_readers = matched_readers_.load(kRelaxed),
          .reader_matches = reader_matches_.load(kRelaxed),
          .incompatible_qos = incompatible_qos_.load(kRelaxed),
          .last_incompatible_policy = last_incompatible_policy_.load(kRelaxed),
          .deadlines_missed = deadlines_missed_.load(kRelaxed),
          .liveliness_lost = liveliness_lost_.load(kRelaxed)};
}

// Cyclone passes cumulative totals: storing them (not incrementing) stays right even if an
// event is coalesced with the next one.
void WriterStatus::on_publication_matched(dds_entity_t /*writer*/,
                                          dds_publication_matched_status_t status, void* self) {
  auto* me = static_cast<WriterStatus*>(self);
  me->matched_readers_.store(status.current_count, kRelaxed);
  me->reader_matches_.store(status.total_count, kRelaxed);
}

void WriterStatus::on_offered_incompatible_qos(dds_entity_t /*writer*/,
                                               dds_offered_incompatible_qos_status_t status,
                                               void* self) {
  auto* me = static_cast<WriterStatus*>(self);
  me->last_incompatible_policy_.store(status.last_policy_id, kRelaxed);
  me->incompatible_qos_.store(status.total_count, kRelaxed);
}

void WriterStatus::on_offered_deadline_missed(dds_entity_t /*writer*/,
                                              dds_offered_deadline_missed_status_t status,
                                              void* self) {
  static_cast<WriterStatus*>(self)->deadlines_missed_.store(status.total_count, kRelaxed);
}

void WriterStatus::on_liveliness_lost(dds_entity_t /*writer*/, dds_liveliness_lost_status_t status,
                                      void* self) {
  static_cast<WriterStatus*>(self)->liveliness_lost_.store(status.total_count, kRelaxed);
}

}  // namespace gyrocompass::component
