#include "gyrocompass/component/heading_message.hpp"

#include <cmath>
#include <numbers>

#include "gyrocompass/component/alignment_state.hpp"

namespace gyrocompass::component {

gyrocompass_Heading make_heading(const estimator::AlignmentSolution& solution,
                                 const std::string& sensor_id, const gyrocompass_Time& stamp,
                                 double window_s, double latitude_deg) noexcept {
  gyrocompass_Heading msg{};
  msg.sensor_id = const_cast<char*>(sensor_id.c_str());  // Cyclone only reads it
  msg.stamp = stamp;
  msg.state = to_idl_state(solution.state);
  if (solution.attitude_valid) {
    msg.heading_rad = solution.attitude.heading_rad;
    msg.heading_std_rad = solution.uncertainty.heading_std_rad;
  } else {
    msg.heading_rad = 0.0;
    msg.heading_std_rad = std::numbers::pi;
  }
  msg.heading_deg = heading_rad_to_deg(msg.heading_rad);
  msg.progress = solution.progress;
  msg.averaging_time_s = solution.averaging_s;
  msg.window_s = window_s;
  msg.samples = solution.samples;
  msg.motion_restarts = solution.motion_restarts;
  msg.latitude_deg = latitude_deg;
  return msg;
}

}  // namespace gyrocompass::component
