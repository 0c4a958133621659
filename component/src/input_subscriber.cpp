#include "gyrocompass/component/input_subscriber.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <utility>

#include "gyrocompass/component/topic_types.hpp"

namespace gyrocompass::component {

namespace {
// Cyclone ignores max_blocking_time on readers; its default, for clarity.
constexpr std::chrono::milliseconds kReaderBlocking{100};
constexpr int kCommandDepth = 16;
constexpr int kAidingDepth = 8;

// Takes the samples of one input topic addressed to `own`, validates them with `validate` and
// appends them as events; a failing take becomes one refused event.
template <typename Msg, typename Validate, typename Store>
void take_inputs(dds::Reader<Msg>& reader, const std::string& own, InputEvent::Topic topic,
                 Validate validate, Store store, std::vector<InputEvent>& events) noexcept {
  try {
    (void)reader.take([&](const Msg& msg, const dds_sample_info_t& info) {
      if (!addressed_to(msg.sensor_id, own)) return;
      auto v = validate(msg);
      InputEvent event = InputEvent::refused(topic, std::move(v.reason));
      event.ok = v.ok;
      store(event, std::move(v.value));
      event.source_timestamp_ns = info.source_timestamp;
      events.push_back(std::move(event));
    });
  } catch (const std::exception& e) {
    try {
      events.push_back(InputEvent::refused(topic, e.what()));
    } catch (...) {
      // Out of memory: drop the report; the next poll tries again.
    }
  }
}
}  // namespace

dds::Qos command_reader_qos() {
  dds::Qos qos;
  qos.reliable(kReaderBlocking).keep_last(kCommandDepth).volatile_durability();
  return qos;
}

dds::Qos position_reader_qos() {
  dds::Qos qos;
  qos.reliable(kReaderBlocking).keep_last(1).volatile_durability();
  return qos;
}

dds::Qos aiding_reader_qos() {
  dds::Qos qos;
  qos.reliable(kReaderBlocking).keep_last(kAidingDepth).volatile_durability();
  return qos;
}

InputSubscriber::InputSubscriber(const dds::Participant& participant, std::string sensor_id)
    : sensor_id_(std::move(sensor_id)),
      command_topic_(participant, kCommandTopic),
      position_topic_(participant, kPositionTopic),
      command_reader_(participant, command_topic_, command_reader_qos()),
      position_reader_(participant, position_topic_, position_reader_qos()),
      velocity_topic_(participant, kVelocityTopic),
      depth_topic_(participant, kDepthTopic),
      velocity_reader_(participant, velocity_topic_, aiding_reader_qos()),
      depth_reader_(participant, depth_topic_, aiding_reader_qos()) {}

void InputSubscriber::poll(std::vector<InputEvent>& events) noexcept {
  auto failed = [&events](InputEvent::Topic topic, const char* what) noexcept {
    try {
      events.push_back(InputEvent::refused(topic, what));
    } catch (...) {
      // Out of memory: drop the report; the next poll tries again.
    }
  };
  try {
    (void)command_reader_.take([&](const gyrocompass_Command& msg, const dds_sample_info_t& info) {
      if (!addressed_to(msg.sensor_id, sensor_id_)) return;
      Validated<CommandRequest> v = validate_command(msg);
      InputEvent event = InputEvent::refused(InputEvent::Topic::kCommand, std::move(v.reason));
      event.ok = v.ok;
      event.command = std::move(v.value);
      event.source_timestamp_ns = info.source_timestamp;
      events.push_back(std::move(event));
    });
  } catch (const std::exception& e) {
    failed(InputEvent::Topic::kCommand, e.what());
  }
  try {
    (void)position_reader_.take(
        [&](const gyrocompass_Position& msg, const dds_sample_info_t& info) {
          if (!addressed_to(msg.sensor_id, sensor_id_)) return;
          Validated<PositionFix> v = validate_position(msg);
          InputEvent event = InputEvent::refused(InputEvent::Topic::kPosition, std::move(v.reason));
          event.ok = v.ok;
          event.position = std::move(v.value);
          event.source_timestamp_ns = info.source_timestamp;
          events.push_back(std::move(event));
        });
  } catch (const std::exception& e) {
    failed(InputEvent::Topic::kPosition, e.what());
  }
  take_inputs(
      velocity_reader_, sensor_id_, InputEvent::Topic::kVelocity, &validate_velocity,
      [](InputEvent& e, VelocityPing&& v) { e.velocity = std::move(v); }, events);
  take_inputs(
      depth_reader_, sensor_id_, InputEvent::Topic::kDepth, &validate_depth,
      [](InputEvent& e, DepthReading&& d) { e.depth = std::move(d); }, events);
  // Carried out in the order written; refusals of a failed take (timestamp 0) come first.
  // std::sort: no allocation, so nothing to throw here.
  std::sort(events.begin(), events.end(), [](const InputEvent& a, const InputEvent& b) {
    return a.source_timestamp_ns < b.source_timestamp_ns;
  });
}

}  // namespace gyrocompass::component
