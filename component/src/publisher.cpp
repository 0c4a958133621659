#include "gyrocompass/component/publisher.hpp"

#include <algorithm>

#include "gyrocompass/component/idl_time.hpp"
#include "gyrocompass/component/topic_qos.hpp"

namespace gyrocompass::component {

Publisher::Publisher(std::uint32_t domain_id)
    : Publisher(PublisherSettings{.domain_id = domain_id}) {}

Publisher::Publisher(const PublisherSettings& settings)
    : participant_(settings.domain_id),
      heading_topic_(participant_, kHeadingTopic),
      attitude_topic_(participant_, kAttitudeTopic),
      health_topic_(participant_, kHealthTopic),
      heading_writer_(participant_, heading_topic_, latest_value_writer_qos(settings.navigation),
                      heading_status_.listener()),
      attitude_writer_(participant_, attitude_topic_,
                       latest_value_writer_qos(settings.navigation, NavigationTopic::kAttitude),
                       attitude_status_.listener()),
      health_writer_(participant_, health_topic_, status_writer_qos(), health_status_.listener()) {
  if (settings.imu_samples) {
    imu_sample_topic_.emplace(participant_, kImuSampleTopic);
    imu_sample_writer_.emplace(participant_, *imu_sample_topic_, sensor_stream_qos(1),
                               imu_sample_status_.listener());
  }
  if (settings.navigation_rate_hz > 0.0) {
    // As Heading (latest value, never blocking), with deadline and lifespan of its own rate.
    NavigationQosSettings navigation = settings.navigation;
    navigation.publish_rate_hz = settings.navigation_rate_hz;
    navigation.attitude_rate_hz = 0.0;
    navigation_topic_.emplace(participant_, kNavigationTopic);
    navigation_writer_.emplace(participant_, *navigation_topic_,
                               latest_value_writer_qos(navigation));
  }
}

PublisherStatus Publisher::status() const noexcept {
  return {.heading = heading_status_.counts(),
          .attitude = attitude_status_.counts(),
          .health = health_status_.counts(),
          .imu_sample = imu_sample_status_.counts()};
}

bool Publisher::publish(const gyrocompass_ImuSample& msg) noexcept {
  if (!imu_sample_writer_) return false;
  return count(imu_sample_writer_->write(msg, from_idl_time(msg.stamp)), kImuSampleTopic);
}

bool Publisher::publish(const gyrocompass_Navigation& msg) noexcept {
  if (!navigation_writer_) return false;
  return count(navigation_writer_->write(msg, from_idl_time(msg.stamp)), kNavigationTopic);
}

bool Publisher::count(dds_return_t result, const char* topic) noexcept {
  if (result >= 0) {
    ++published_count_;
    return true;
  }
  ++publish_errors_;
  try {
    last_error_ = std::string("writing ") + topic + ": " + dds_strretcode(result);
  } catch (...) {
    // Out of memory for the text: the counter still says it.
  }
  return false;
}

bool Publisher::publish(const gyrocompass_Heading& msg) noexcept {
  return count(heading_writer_.write(msg, from_idl_time(msg.stamp)), kHeadingTopic);
}

bool Publisher::publish(const gyrocompass_Attitude& msg) noexcept {
  return count(attitude_writer_.write(msg, from_idl_time(msg.stamp)), kAttitudeTopic);
}

bool Publisher::publish(const gyrocompass_Health& msg) noexcept {
  return count(health_writer_.write(msg, from_idl_time(msg.stamp)), kHealthTopic);
}

bool Publisher::wait_for_acks(std::chrono::nanoseconds timeout) noexcept {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  bool all_acked = true;
  auto remaining = [&] {
    return std::max(std::chrono::nanoseconds{0},
                    std::chrono::duration_cast<std::chrono::nanoseconds>(
                        deadline - std::chrono::steady_clock::now()));
  };
  all_acked &= heading_writer_.wait_for_acks(remaining()) == DDS_RETCODE_OK;
  all_acked &= attitude_writer_.wait_for_acks(remaining()) == DDS_RETCODE_OK;
  all_acked &= health_writer_.wait_for_acks(remaining()) == DDS_RETCODE_OK;
  if (navigation_writer_) {
    all_acked &= navigation_writer_->wait_for_acks(remaining()) == DDS_RETCODE_OK;
  }
  return all_acked;
}

}  // namespace gyrocompass::component
