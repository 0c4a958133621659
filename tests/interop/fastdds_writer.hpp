#pragma once

// A Fast DDS 2.9 writer for the interop tests: RELIABLE, VOLATILE, KEEP_LAST `depth`, default
// partition, the QoS a foreign node sending Command or Position to gyrocompass would use
// (gyrocompass's readers: RELIABLE, VOLATILE, KEEP_LAST 16 / 1, docs/topics.md).

#include <chrono>
#include <cstdint>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <stdexcept>
#include <string>

#include "fastdds_participant.hpp"

namespace gyrocompass::test {

template <typename PubSubType>
class FastDdsWriter {
 public:
  using Data = typename PubSubType::type;

  FastDdsWriter(FastDdsParticipant& p, const std::string& topic_name, std::int32_t depth)
      : type_(new PubSubType()) {
    namespace fdds = eprosima::fastdds::dds;
    topic_ = p.make_topic(type_, topic_name);
    fdds::DataWriterQos qos = fdds::DATAWRITER_QOS_DEFAULT;
    qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
    qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = depth;
    writer_ = p.publisher()->create_datawriter(topic_, qos);
    if (writer_ == nullptr)
      throw std::runtime_error("Fast DDS: cannot create writer " + topic_name);
  }

  [[nodiscard]] const std::string& type_name() const { return type_.get_type_name(); }

  /// Writes one sample; false when Fast DDS refused it.
  bool write(Data& sample) { return writer_->write(&sample); }

  /// Readers matched right now.
  [[nodiscard]] std::int32_t matched_readers() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

  /// Waits up to `timeout` until every matched reliable reader acknowledged what was written.
  bool wait_for_acks(std::chrono::milliseconds timeout) {
    const eprosima::fastrtps::Duration_t wait(
        static_cast<std::int32_t>(timeout.count() / 1000),
        static_cast<std::uint32_t>(timeout.count() % 1000) * 1000000U);
    return writer_->wait_for_acknowledgments(wait) == ReturnCode::RETCODE_OK;
  }

 private:
  using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;
  eprosima::fastdds::dds::TypeSupport type_;
  eprosima::fastdds::dds::Topic* topic_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

}  // namespace gyrocompass::test
