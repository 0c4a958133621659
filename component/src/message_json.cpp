#include "gyrocompass/component/message_json.hpp"

#include <cstddef>

#include "gyrocompass/component/alignment_state.hpp"
#include "gyrocompass/component/input_health.hpp"

namespace gyrocompass::component {

namespace {

nlohmann::json stamp_json(const gyrocompass_Time& t) {
  return {{"sec", t.sec}, {"nanosec", t.nanosec}};
}

template <typename T, std::size_t N>
nlohmann::json array_json(const T (&values)[N]) {
  nlohmann::json out = nlohmann::json::array();
  for (const T& v : values) out.push_back(v);
  return out;
}

const char* text(const char* s) { return s != nullptr ? s : ""; }

}  // namespace

nlohmann::json to_json(const gyrocompass_Heading& msg) {
  return {{"sensor_id", text(msg.sensor_id)},
          {"stamp", stamp_json(msg.stamp)},
          {"state", state_name(msg.state)},
          {"heading_rad", msg.heading_rad},
          {"heading_deg", msg.heading_deg},
          {"heading_std_rad", msg.heading_std_rad},
          {"progress", msg.progress},
          {"averaging_time_s", msg.averaging_time_s},
          {"window_s", msg.window_s},
          {"samples", msg.samples},
          {"motion_restarts", msg.motion_restarts},
          {"latitude_deg", msg.latitude_deg}};
}

nlohmann::json to_json(const gyrocompass_Attitude& msg) {
  return {{"sensor_id", text(msg.sensor_id)},
          {"stamp", stamp_json(msg.stamp)},
          {"state", state_name(msg.state)},
          {"roll_rad", msg.roll_rad},
          {"pitch_rad", msg.pitch_rad},
          {"yaw_rad", msg.yaw_rad},
          {"q_nb_w", msg.q_nb_w},
          {"q_nb_x", msg.q_nb_x},
          {"q_nb_y", msg.q_nb_y},
          {"q_nb_z", msg.q_nb_z},
          {"covariance_rpy_rad2", array_json(msg.covariance_rpy_rad2)}};
}

nlohmann::json to_json(const gyrocompass_ImuSample& msg) {
  return {{"sensor_id", text(msg.sensor_id)},
          {"stamp", stamp_json(msg.stamp)},
          {"t_device_ns", msg.t_device_ns},
          {"gyro_rad_s", array_json(msg.gyro_rad_s)},
          {"accel_m_s2", array_json(msg.accel_m_s2)},
          {"temperature_c", msg.temperature_c},
          {"status", msg.status},
          {"sequence", msg.sequence}};
}

nlohmann::json to_json(const gyrocompass_Calibration& msg) {
  return {{"sensor_id", text(msg.sensor_id)},
          {"stamp", stamp_json(msg.stamp)},
          {"gyro_bias_rad_s", array_json(msg.gyro_bias_rad_s)},
          {"accel_bias_m_s2", array_json(msg.accel_bias_m_s2)},
          {"gyro_bias_std_rad_s", array_json(msg.gyro_bias_std_rad_s)},
          {"accel_bias_std_m_s2", array_json(msg.accel_bias_std_m_s2)},
          {"method", text(msg.method)},
          {"poses", msg.poses}};
}

nlohmann::json to_json(const gyrocompass_Health& msg) {
  return {{"sensor_id", text(msg.sensor_id)},
          {"stamp", stamp_json(msg.stamp)},
          {"source", text(msg.source)},
          {"state", state_name(msg.state)},
          {"source_state", source_state_name(msg.source_state)},
          {"frames_ok", msg.frames_ok},
          {"crc_errors", msg.crc_errors},
          {"resyncs", msg.resyncs},
          {"bytes_discarded", msg.bytes_discarded},
          {"sequence_gaps", msg.sequence_gaps},
          {"truncated_bytes", msg.truncated_bytes},
          {"parse_errors", msg.parse_errors},
          {"io_errors", msg.io_errors},
          {"axis_invalid", array_json(msg.axis_invalid)},
          {"samples_invalid", msg.samples_invalid},
          {"samples_total", msg.samples_total},
          {"measured_rate_hz", msg.measured_rate_hz},
          {"nominal_rate_hz", msg.nominal_rate_hz},
          {"temperature_c", msg.temperature_c},
          {"published_count", msg.published_count},
          {"publish_errors", msg.publish_errors},
          {"last_error", text(msg.last_error)},
          {"device_rate_hz", msg.device_rate_hz},
          {"rate_used_hz", msg.rate_used_hz},
          {"rate_implausible", msg.rate_implausible},
          {"arrival_jitter_s", msg.arrival_jitter_s},
          {"timing_outliers", msg.timing_outliers},
          {"sequence_gap_events", msg.sequence_gap_events},
          {"over_temperature", msg.over_temperature},
          {"over_temperature_limit_c", msg.over_temperature_limit_c},
          {"over_temperature_frames", msg.over_temperature_frames},
          {"device_state", device_state_name(msg.device_state)},
          {"disconnects", msg.disconnects},
          {"reconnects", msg.reconnects},
          {"reconnect_failures", msg.reconnect_failures},
          {"stalls", msg.stalls},
          {"can_error_frames", msg.can_error_frames},
          {"can_dropped_messages", msg.can_dropped_messages},
          {"can_ignored_frames", msg.can_ignored_frames},
          {"can_last_error", text(msg.can_last_error)},
          {"bit_queried", msg.bit_queried},
          {"bit_passed", msg.bit_passed},
          {"bit_summary", text(msg.bit_summary)},
          {"heading_readers", msg.heading_readers},
          {"attitude_readers", msg.attitude_readers},
          {"health_readers", msg.health_readers},
          {"reader_matches", msg.reader_matches},
          {"incompatible_qos_readers", msg.incompatible_qos_readers},
          {"last_incompatible_policy", msg.last_incompatible_policy},
          {"deadlines_missed", msg.deadlines_missed},
          {"liveliness_lost", msg.liveliness_lost},
          {"commands_accepted", msg.commands_accepted},
          {"commands_rejected", msg.commands_rejected},
          {"positions_accepted", msg.positions_accepted},
          {"positions_rejected", msg.positions_rejected},
          {"last_input_rejection", text(msg.last_input_rejection)},
          {"position_latitude_deg", msg.position_latitude_deg},
          {"position_height_m", msg.position_height_m},
          {"campaign_state", campaign_state_name(msg.campaign_state)},
          {"poses_collected", msg.poses_collected},
          {"poses_required", msg.poses_required},
          {"campaign_prompt", text(msg.campaign_prompt)},
          {"alignment_method", text(msg.alignment_method)},
          {"north_finding", text(msg.north_finding)},
          {"north_finding_progress", msg.north_finding_progress},
          {"velocities_accepted", msg.velocities_accepted},
          {"velocities_rejected", msg.velocities_rejected},
          {"velocities_used", msg.velocities_used},
          {"velocities_gated", msg.velocities_gated},
          {"velocities_invalid", msg.velocities_invalid},
          {"velocities_stale", msg.velocities_stale},
          {"depths_accepted", msg.depths_accepted},
          {"depths_rejected", msg.depths_rejected},
          {"depths_used", msg.depths_used},
          {"depths_gated", msg.depths_gated},
          {"depths_invalid", msg.depths_invalid},
          {"depths_stale", msg.depths_stale}};
}

nlohmann::json to_json(const gyrocompass_Navigation& msg) {
  return {{"sensor_id", text(msg.sensor_id)},
          {"stamp", stamp_json(msg.stamp)},
          {"state", state_name(msg.state)},
          {"velocity_aided", msg.velocity_aided},
          {"depth_aided", msg.depth_aided},
          {"velocity_ned_m_s", array_json(msg.velocity_ned_m_s)},
          {"velocity_covariance_m2_s2", array_json(msg.velocity_covariance_m2_s2)},
          {"position_ned_m", array_json(msg.position_ned_m)},
          {"position_covariance_m2", array_json(msg.position_covariance_m2)},
          {"distance_m", msg.distance_m}};
}

nlohmann::json to_json(const gyrocompass_Velocity& msg) {
  return {{"sensor_id", text(msg.sensor_id)},
          {"stamp", stamp_json(msg.stamp)},
          {"valid", msg.valid},
          {"velocity_dvl_m_s", array_json(msg.velocity_dvl_m_s)},
          {"sigma_m_s", array_json(msg.sigma_m_s)},
          {"source", text(msg.source)}};
}

nlohmann::json to_json(const gyrocompass_Depth& msg) {
  return {{"sensor_id", text(msg.sensor_id)},
          {"stamp", stamp_json(msg.stamp)},
          {"valid", msg.valid},
          {"depth_m", msg.depth_m},
          {"sigma_m", msg.sigma_m},
          {"source", text(msg.source)}};
}

}  // namespace gyrocompass::component
