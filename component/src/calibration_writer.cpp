#include "gyrocompass/component/calibration_writer.hpp"

#include "gyrocompass/component/idl_time.hpp"
#include "gyrocompass/component/topic_qos.hpp"
#include "gyrocompass/component/topic_types.hpp"

namespace gyrocompass::component {

CalibrationWriter::CalibrationWriter(const dds::Participant& participant)
    : topic_(participant, kCalibrationTopic), writer_(participant, topic_, status_writer_qos()) {}

bool CalibrationWriter::publish(const gyrocompass_Calibration& msg) noexcept {
  const dds_return_t result = writer_.write(msg, from_idl_time(msg.stamp));
  if (result >= 0) {
    ++published_count_;
    return true;
  }
  ++publish_errors_;
  try {
    last_error_ = std::string("writing ") + kCalibrationTopic + ": " + dds_strretcode(result);
  } catch (...) {
    // Out of memory for the text: the counter still says it.
  }
  return false;
}

bool CalibrationWriter::wait_for_acks(std::chrono::nanoseconds timeout) noexcept {
  return writer_.wait_for_acks(timeout) == DDS_RETCODE_OK;
}

}  // namespace gyrocompass::component
