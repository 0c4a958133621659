#pragma once

// A Fast DDS type support for a ROS 2 message of ros2_messages.hpp, as an rmw layer provides
// one: registered under the rmw DDS type name of the message's ROS type, keyless, XCDR1
// (encapsulation CDR_LE or CDR_BE on reading, CDR_LE on writing), encoded by ros2_cdr.hpp.
// Nothing here comes from gyrocompass's IDL or from fastddsgen.

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>

#include <cstdint>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <functional>

#include "ros2/rmw_names.hpp"
#include "ros2/ros2_cdr.hpp"

namespace gyrocompass::test::ros2 {

template <typename Message>
class RosTypeSupport : public eprosima::fastdds::dds::TopicDataType {
 public:
  using type = Message;

  RosTypeSupport() {
    setName(dds_type_name(Message::kRosType).c_str());
    m_typeSize = 4 + kMaxPayloadBytes;  // the encapsulation header and the data
    m_isGetKeyDefined = false;          // ROS 2 topics are keyless
  }

  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    const auto& message = *static_cast<const Message*>(data);
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->max_size);
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::LITTLE_ENDIANNESS,
                               eprosima::fastcdr::Cdr::DDS_CDR);
    payload->encapsulation = CDR_LE;
    try {
      cdr.serialize_encapsulation();
      ros2::serialize(cdr, message);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
    payload->length = static_cast<std::uint32_t>(cdr.getSerializedDataLength());
    return true;
  }

  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    auto& message = *static_cast<Message*>(data);
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->length);
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                               eprosima::fastcdr::Cdr::DDS_CDR);
    try {
      cdr.read_encapsulation();  // takes the byte order from the header
      payload->encapsulation =
          cdr.endianness() == eprosima::fastcdr::Cdr::BIG_ENDIANNESS ? CDR_BE : CDR_LE;
      ros2::deserialize(cdr, message);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
    return true;
  }

  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] { return 4 + max_cdr_size(*static_cast<const Message*>(data)); };
  }

  void* createData() override { return new Message(); }
  void deleteData(void* data) override { delete static_cast<Message*>(data); }

  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }

 private:
  static constexpr std::uint32_t kMaxPayloadBytes = 4096;  // an Imu with a frame_id < 3 kB
};

using ImuTypeSupport = RosTypeSupport<Imu>;
using Float64TypeSupport = RosTypeSupport<Float64>;

}  // namespace gyrocompass::test::ros2
