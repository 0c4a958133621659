#include "gyrocompass/component/health_message.hpp"

#include "gyrocompass/component/alignment_state.hpp"

namespace gyrocompass::component {

gyrocompass_DeviceState to_idl_device_state(hal::DeviceState state) noexcept {
  switch (state) {
    case hal::DeviceState::kNotApplicable:
      return gyrocompass_DEVICE_NOT_APPLICABLE;
    case hal::DeviceState::kConnected:
      return gyrocompass_DEVICE_CONNECTED;
    case hal::DeviceState::kStalled:
      return gyrocompass_DEVICE_STALLED;
    case hal::DeviceState::kDisconnected:
      return gyrocompass_DEVICE_DISCONNECTED;
    case hal::DeviceState::kReconnecting:
      return gyrocompass_DEVICE_RECONNECTING;
  }
  return gyrocompass_DEVICE_NOT_APPLICABLE;
}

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
  const hal::SourceHealth& src = in.source;
  msg.device_rate_hz = src.measured_rate_hz;
  msg.rate_used_hz = src.rate_used_hz;
  msg.rate_implausible = src.rate_implausible;
  msg.arrival_jitter_s = src.arrival_jitter_s;
  msg.timing_outliers = src.timing_outliers;
  msg.sequence_gap_events = src.sequence_gap_events;
  msg.over_temperature = src.over_temperature;
  msg.over_temperature_limit_c = src.over_temperature_limit_c;
  msg.over_temperature_frames = src.over_temperature_frames;
  msg.device_state = to_idl_device_state(src.device_state);
  msg.disconnects = src.disconnects;
  msg.reconnects = src.reconnects;
  msg.reconnect_failures = src.reconnect_failures;
  msg.stalls = src.stalls;
  msg.can_error_frames = src.can_error_frames;
  msg.can_dropped_messages = src.can_dropped_messages;
  msg.can_ignored_frames = src.can_ignored_frames;
  msg.can_last_error = const_cast<char*>(src.can_last_error.c_str());
  msg.bit_queried = src.bit.queried;
  msg.bit_passed = src.bit.passed();
  msg.bit_summary = const_cast<char*>(in.bit_summary.c_str());
  const WriterStatusCounts dds = in.dds_status.total();
  msg.heading_readers = in.dds_status.heading.matched_readers;
  msg.attitude_readers = in.dds_status.attitude.matched_readers;
  msg.health_readers = in.dds_status.health.matched_readers;
  msg.reader_matches = dds.reader_matches;
  msg.incompatible_qos_readers = dds.incompatible_qos;
  msg.last_incompatible_policy = dds.last_incompatible_policy;
  msg.deadlines_missed = dds.deadlines_missed;
  msg.liveliness_lost = dds.liveliness_lost;
  fill_input_health(msg, in.inputs);
  return msg;
}

}  // namespace gyrocompass::component
