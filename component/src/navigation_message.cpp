#include "gyrocompass/component/navigation_message.hpp"

#include "gyrocompass/component/alignment_state.hpp"

namespace gyrocompass::component {

namespace {

void copy_row_major(const Eigen::Matrix3d& m, double (&out)[9]) noexcept {
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) out[3 * row + col] = m(row, col);
  }
}

}  // namespace

gyrocompass_Navigation make_navigation(const estimator::NavigationSolution& navigation,
                                       estimator::AlignmentState state,
                                       const std::string& sensor_id,
                                       const gyrocompass_Time& stamp) noexcept {
  gyrocompass_Navigation msg{};
  msg.sensor_id = const_cast<char*>(sensor_id.c_str());  // Cyclone only reads it
  msg.stamp = stamp;
  msg.state = to_idl_state(state);
  msg.velocity_aided = navigation.velocity_aided;
  msg.depth_aided = navigation.depth_aided;
  for (int i = 0; i < 3; ++i) {
    msg.velocity_ned_m_s[i] = navigation.velocity_n_m_s[i];
    msg.position_ned_m[i] = navigation.position_n_m[i];
  }
  copy_row_major(navigation.velocity_cov_m2_s2, msg.velocity_covariance_m2_s2);
  copy_row_major(navigation.position_cov_m2, msg.position_covariance_m2);
  msg.distance_m = navigation.distance_m;
  return msg;
}

}  // namespace gyrocompass::component
