#include "gyrocompass/component/topic_qos.hpp"

#include <chrono>

namespace gyrocompass::component {

namespace {
constexpr std::chrono::nanoseconds kNeverBlock{0};
// Readers: how long a reliable reader's own operations may block is irrelevant; Cyclone
// ignores max_blocking_time on readers. Use its default (100 ms) for clarity.
constexpr std::chrono::milliseconds kReaderBlocking{100};
}  // namespace

dds::Qos latest_value_writer_qos() {
  dds::Qos qos;
  qos.reliable(kNeverBlock).keep_last(1).volatile_durability();
  return qos;
}

dds::Qos latest_value_reader_qos(int depth) {
  dds::Qos qos;
  qos.reliable(kReaderBlocking).keep_last(depth).volatile_durability();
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
  qos.best_effort().keep_last(depth).volatile_durability();
  return qos;
}

}  // namespace gyrocompass::component
