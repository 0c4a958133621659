#include "gyrocompass/component/health_message.hpp"

#include "gyrocompass/component/alignment_state.hpp"

namespace gyrocompass::component {

gyrocompass_Health make_health(const HealthInputs& in) noexcept {
  gyrocompass_Health msg{};
  msg.sensor_id = const_cast<char*>(in.sensor_id.c_str());  // Cyclone only reads the strings
  msg.stamp = in.stamp;
  msg.source = const_cast<char*>(in.source_description.c_str());
  msg.state = to_idl_state(in.solution.state);
  msg.source_state = in.source_state;
  msg.frames_ok = in.source.frames_ok;
  msg.crc_errors = in.source.crc_errors;
  msg.resyncs = in.source.resyncs;
  msg.bytes_discarded = in.source.bytes_discarded;
  msg.sequence_gaps = in.source.sequence_gaps;
  msg.truncated_bytes = in.source.truncated_bytes;
  msg.parse_errors = in.source.parse_errors;
  msg.io_errors = in.source.io_errors;
  for (std::size_t i = 0; i < in.source.axis_invalid.size(); ++i) {
    msg.axis_invalid[i] = in.source.axis_invalid[i];
  }
  msg.samples_invalid = in.solution.invalid_samples;
  msg.samples_total = in.samples_total;
  msg.measured_rate_hz = in.measured_rate_hz;
  msg.nominal_rate_hz = in.nominal_rate_hz;
  msg.temperature_c = in.temperature_c;
  msg.published_count = in.published_count;
  msg.publish_errors = in.publish_errors;
  msg.last_error = const_cast<char*>(in.last_error.c_str());
  fill_input_health(msg, in.inputs);
  return msg;
}

}  // namespace gyrocompass::component
