#include "gyrocompass/component/topic_qos.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>

namespace gyrocompass::component {

namespace {
constexpr std::chrono::nanoseconds kNeverBlock{0};
// Readers: how long a reliable reader's own operations may block is irrelevant; Cyclone
// ignores max_blocking_time on readers. Use its default (100 ms) for clarity.
constexpr std::chrono::milliseconds kReaderBlocking{100};
constexpr int kDeadlinePeriods = 3;
constexpr int kLifespanPeriods = 5;
constexpr int kLeasePeriods = 10;
constexpr std::chrono::seconds kMinLease{1};
// Writer history of Heading/Attitude: readers keep the latest value (KEEP_LAST 1), but the
// writer keeps the last 3 so that a sample lost on a lossy tether can still be repaired when
// the next one reveals the gap (with 1 it would be replaced before the NACK arrives).
constexpr int kNavigationWriterDepth = 3;
}  // namespace

NavigationTiming navigation_timing(double publish_rate_hz) {
  assert(publish_rate_hz > 0.0);
  const auto period = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(1.0 / publish_rate_hz));
  return {.deadline = kDeadlinePeriods * period,
          .lifespan = kLifespanPeriods * period,
          .lease = std::max<std::chrono::nanoseconds>(kLeasePeriods * period, kMinLease)};
}

NavigationTiming navigation_timing(const NavigationQosSettings& settings, NavigationTopic topic) {
  const NavigationTiming heading = navigation_timing(settings.publish_rate_hz);
  if (topic == NavigationTopic::kHeading || settings.attitude_rate_hz <= 0.0) return heading;
  NavigationTiming attitude = navigation_timing(settings.attitude_rate_hz);
  attitude.lease = heading.lease;
  return attitude;
}

dds::Qos latest_value_writer_qos(const NavigationQosSettings& settings, NavigationTopic topic) {
  const NavigationTiming timing = navigation_timing(settings, topic);
  dds::Qos qos;
  qos.reliable(kNeverBlock)
      .keep_last(kNavigationWriterDepth)
      .volatile_durability()
      .deadline(timing.deadline)
      .lifespan(timing.lifespan)
      .liveliness_automatic(timing.lease);
  if (settings.ownership == Ownership::kExclusive) {
    qos.exclusive_ownership(settings.ownership_strength);
  } else {
    qos.shared_ownership();
  }
  return qos;
}

dds::Qos latest_value_reader_qos(int depth, Ownership ownership) {
  dds::Qos qos;
  qos.reliable(kReaderBlocking).keep_last(depth).volatile_durability();
  if (ownership == Ownership::kExclusive) {
    qos.exclusive_ownership();
  } else {
    qos.shared_ownership();
  }
  return qos;
}

dds::Qos status_writer_qos() {
  dds::Qos qos;
  qos.reliable(kNeverBlock).keep_last(1).transient_local(1);
  return qos;
}

dds::Qos status_reader_qos(int depth) {
  dds::Qos qos;
  qos.reliable(kReaderBlocking).keep_last(depth).transient_local(1);
  return qos;
}

dds::Qos sensor_stream_qos(int depth) {
  dds::Qos qos;
  qos.best_effort().keep_last(depth).volatile_durability().partition(kOnboardPartition);
  return qos;
}

}  // namespace gyrocompass::component
