#pragma once

// A Fast DDS 2.9 domain participant for the interop tests: UDPv4 on loopback only, with initial
// peers at the RTPS well-known unicast discovery ports of 127.0.0.1, because the Cyclone side of
// the tests runs without multicast (tests/component/cyclonedds-loopback.xml). It owns one
// publisher and one subscriber per partition ("" = the default partition) and deletes everything
// it created.

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <cstdint>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

namespace gyrocompass::test {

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

  /// The subscriber of `partition` ("" = the default partition), created on first use.
  eprosima::fastdds::dds::Subscriber* subscriber(const std::string& partition = {}) {
    namespace fdds = eprosima::fastdds::dds;
    auto it = subscribers_.find(partition);
    if (it != subscribers_.end()) return it->second;
    fdds::SubscriberQos qos = fdds::SUBSCRIBER_QOS_DEFAULT;
    if (!partition.empty()) qos.partition().push_back(partition.c_str());
    fdds::Subscriber* s = participant_->create_subscriber(qos);
    if (s == nullptr) throw std::runtime_error("Fast DDS: cannot create subscriber");
    subscribers_.emplace(partition, s);
    return s;
  }

  /// The publisher (default partition), created on first use.
  eprosima::fastdds::dds::Publisher* publisher() {
    if (publisher_ == nullptr) {
      publisher_ = participant_->create_publisher(eprosima::fastdds::dds::PUBLISHER_QOS_DEFAULT);
      if (publisher_ == nullptr) throw std::runtime_error("Fast DDS: cannot create publisher");
    }
    return publisher_;
  }

  /// Registers `type` (under its own name) and creates the topic `topic_name` of it.
  eprosima::fastdds::dds::Topic* make_topic(eprosima::fastdds::dds::TypeSupport& type,
                                            const std::string& topic_name) {
    using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;
    if (type.register_type(participant_) != ReturnCode::RETCODE_OK) {
      throw std::runtime_error("Fast DDS: cannot register type " + type.get_type_name());
    }
    eprosima::fastdds::dds::Topic* topic = participant_->create_topic(
        topic_name, type.get_type_name(), eprosima::fastdds::dds::TOPIC_QOS_DEFAULT);
    if (topic == nullptr) throw std::runtime_error("Fast DDS: cannot create topic " + topic_name);
    return topic;
  }

 private:
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Subscriber*> subscribers_;
};

}  // namespace gyrocompass::test
