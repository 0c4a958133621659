#pragma once

#include <gyrocompass.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "gyrocompass/component/aiding_validation.hpp"
#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/qos.hpp"
#include "gyrocompass/component/dds/reader.hpp"
#include "gyrocompass/component/dds/topic.hpp"
#include "gyrocompass/component/input_validation.hpp"

namespace gyrocompass::component {

/// One input taken from DDS and validated.
struct InputEvent {
  enum class Topic : std::uint8_t { kCommand, kPosition, kVelocity, kDepth };
  Topic topic = Topic::kCommand;
  bool ok = false;
  std::string reason;                    ///< why it was refused (ok false)
  CommandRequest command;                ///< kCommand and ok
  PositionFix position;                  ///< kPosition and ok
  VelocityPing velocity;                 ///< kVelocity and ok (stamp still on the wall clock)
  DepthReading depth;                    ///< kDepth and ok
  std::int64_t source_timestamp_ns = 0;  ///< the writer's DDS source timestamp (poll() order)

  [[nodiscard]] static InputEvent refused(Topic topic, std::string why) {
    InputEvent e;
    e.topic = topic;
    e.reason = std::move(why);
    return e;
  }
};

/// Command reader: RELIABLE, VOLATILE (a command is never replayed to a component that starts
/// later), KEEP_LAST 16. Matches reliable writers of any durability.
[[nodiscard]] dds::Qos command_reader_qos();
/// Position reader: RELIABLE, VOLATILE, KEEP_LAST 1 per instance (only the newest fix matters).
[[nodiscard]] dds::Qos position_reader_qos();
/// Velocity, Depth readers: RELIABLE, VOLATILE, KEEP_LAST 8 per instance (a 10 Hz DVL between
/// two polls fits; the filter uses the newest ping of a block and counts the others stale).
[[nodiscard]] dds::Qos aiding_reader_qos();

/// The input readers of `gyrocompass run` (Command, Position, Velocity, Depth). poll() takes what
/// arrived with dds_take (never waits), keeps the samples addressed to this sensor_id (or "*") and
/// validates them; it never throws, so the sample loop can call it.
class InputSubscriber {
 public:
  /// @throws dds::Error when a topic or reader cannot be created.
  InputSubscriber(const dds::Participant& participant, std::string sensor_id);

  /// Appends the inputs that arrived since the last call to `events`, in arrival order per topic
  /// (in the order they were written: by DDS source timestamp, across the topics, so that a
  /// Position sent after a set_position Command wins). A failing take is reported as one refused
  /// event with the DDS error.
  void poll(std::vector<InputEvent>& events) noexcept;

 private:
  std::string sensor_id_;
  dds::Topic<gyrocompass_Command> command_topic_;
  dds::Topic<gyrocompass_Position> position_topic_;
  dds::Reader<gyrocompass_Command> command_reader_;
  dds::Reader<gyrocompass_Position> position_reader_;
  dds::Topic<gyrocompass_Velocity> velocity_topic_;
  dds::Topic<gyrocompass_Depth> depth_topic_;
  dds::Reader<gyrocompass_Velocity> velocity_reader_;
  dds::Reader<gyrocompass_Depth> depth_reader_;
};

}  // namespace gyrocompass::component
