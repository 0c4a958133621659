#pragma once

// A Fast DDS 2.9 subscriber for the interop tests: one participant on loopback (UDPv4 only,
// initial peers at the RTPS well-known unicast discovery ports of 127.0.0.1, because the Cyclone
// side of the tests runs without multicast, see tests/component/cyclonedds-loopback.xml) and
// reliable KEEP_LAST readers of fastddsgen-generated types.

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <chrono>
#include <cstdint>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace gyrocompass::test {

/// A Fast DDS domain participant with one subscriber; deletes everything it created.
class FastDdsParticipant {
 public:
  explicit FastDdsParticipant(std::uint32_t domain_id) {
    namespace fdds = eprosima::fastdds::dds;
    fdds::DomainParticipantQos qos;
    qos.name("gyrocompass interop test (Fast DDS)");
    qos.transport().use_builtin_transports = false;
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList.emplace_back("127.0.0.1");
    qos.transport().user_transports.push_back(udp);
    // Cyclone's participants listen on 7400 + 250 * domain + 10 + 2 * index (index 0..9).
    for (std::uint32_t index = 0; index < 10; ++index) {
      eprosima::fastrtps::rtps::Locator_t peer;
      eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, 127, 0, 0, 1);
      peer.port = 7400 + 250 * domain_id + 10 + 2 * index;
      qos.wire_protocol().builtin.initialPeersList.push_back(peer);
    }
    participant_ = fdds::DomainParticipantFactory::get_instance()->create_participant(
        static_cast<fdds::DomainId_t>(domain_id), qos);
    if (participant_ == nullptr) throw std::runtime_error("Fast DDS: cannot create participant");
    subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    if (subscriber_ == nullptr) throw std::runtime_error("Fast DDS: cannot create subscriber");
  }
  ~FastDdsParticipant() {
    participant_->delete_contained_entities();
    eprosima::fastdds::dds::DomainParticipantFactory::get_instance()->delete_participant(
        participant_);
  }
  FastDdsParticipant(const FastDdsParticipant&) = delete;
  FastDdsParticipant& operator=(const FastDdsParticipant&) = delete;

  [[nodiscard]] eprosima::fastdds::dds::DomainParticipant* participant() const {
    return participant_;
  }
  [[nodiscard]] eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }

 private:
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
};

/// A reliable, volatile KEEP_LAST `depth` reader of the generated type PubSubType::type on
/// `topic_name`, registered under the type name fastddsgen gave it (the IDL scoped name).
template <typename PubSubType>
class FastDdsReader {
 public:
  using Data = typename PubSubType::type;

  FastDdsReader(FastDdsParticipant& p, const std::string& topic_name, std::int32_t depth = 1000)
      : type_(new PubSubType()) {
    namespace fdds = eprosima::fastdds::dds;
    if (type_.register_type(p.participant()) != ReturnCode::RETCODE_OK) {
      throw std::runtime_error("Fast DDS: cannot register type " + type_.get_type_name());
    }
    topic_ =
        p.participant()->create_topic(topic_name, type_.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (topic_ == nullptr) throw std::runtime_error("Fast DDS: cannot create topic " + topic_name);
    fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
    qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
    qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = depth;
    reader_ = p.subscriber()->create_datareader(topic_, qos);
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
  eprosima::fastdds::dds::TypeSupport type_;
  eprosima::fastdds::dds::Topic* topic_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace gyrocompass::test
