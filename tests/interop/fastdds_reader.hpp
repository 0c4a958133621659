#pragma once

// A Fast DDS 2.9 reader for the interop tests: a data reader of PubSubType::type (a
// fastddsgen-generated type, or the hand-written ROS 2 types of ros2/) on one topic, with the
// QoS a foreign subscriber would ask for.

#include <chrono>
#include <cstdint>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "fastdds_participant.hpp"

namespace gyrocompass::test {

/// What the reader requests. The defaults: RELIABLE, VOLATILE, KEEP_LAST 1000, default partition.
struct ReaderQos {
  bool reliable = true;
  bool transient_local = false;
  std::int32_t depth = 1000;
  std::string partition;  ///< "" = the default partition

  /// RELIABLE, VOLATILE, KEEP_LAST `n` (Heading, Attitude; ROS 2 "default" profile).
  static ReaderQos reliable_volatile(std::int32_t n) { return {true, false, n, {}}; }
  /// RELIABLE, TRANSIENT_LOCAL, KEEP_LAST `n` (Health, Calibration).
  static ReaderQos reliable_transient_local(std::int32_t n) { return {true, true, n, {}}; }
  /// BEST_EFFORT, VOLATILE, KEEP_LAST `n` in `partition_name` (ImuSample; ROS 2 "sensor data").
  static ReaderQos best_effort(std::int32_t n, std::string partition_name = {}) {
    return {false, false, n, std::move(partition_name)};
  }
};

/// A reader of PubSubType::type on `topic_name`, registered under the type's own name.
template <typename PubSubType>
class FastDdsReader {
 public:
  using Data = typename PubSubType::type;

  FastDdsReader(FastDdsParticipant& p, const std::string& topic_name, const ReaderQos& q = {})
      : type_(new PubSubType()) {
    namespace fdds = eprosima::fastdds::dds;
    topic_ = p.make_topic(type_, topic_name);
    fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
    qos.reliability().kind =
        q.reliable ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS;
    qos.durability().kind =
        q.transient_local ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
    qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = q.depth;
    // Fast DDS caps a KEEP_LAST depth at max_samples_per_instance (default 400): lift the cap.
    qos.resource_limits().max_instances = kMaxInstances;
    qos.resource_limits().max_samples_per_instance = q.depth;
    qos.resource_limits().max_samples = kMaxInstances * q.depth;
    reader_ = p.subscriber(q.partition)->create_datareader(topic_, qos);
    if (reader_ == nullptr)
      throw std::runtime_error("Fast DDS: cannot create reader " + topic_name);
  }

  [[nodiscard]] const std::string& type_name() const { return type_.get_type_name(); }

  /// Waits up to `timeout` for data and appends every sample taken.
  void drain(std::vector<Data>& out, std::chrono::milliseconds timeout) {
    const eprosima::fastrtps::Duration_t wait(
        static_cast<std::int32_t>(timeout.count() / 1000),
        static_cast<std::uint32_t>(timeout.count() % 1000) * 1000000U);
    if (!reader_->wait_for_unread_message(wait)) return;
    Data data;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&data, &info) == ReturnCode::RETCODE_OK) {
      if (info.valid_data) out.push_back(data);
    }
  }

  /// Writers matched right now.
  [[nodiscard]] std::int32_t matched_writers() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count;
  }

 private:
  using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;
  static constexpr std::int32_t kMaxInstances = 10;  // sensor_ids in one test: a few
  eprosima::fastdds::dds::TypeSupport type_;
  eprosima::fastdds::dds::Topic* topic_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace gyrocompass::test
