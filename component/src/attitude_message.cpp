#include "gyrocompass/component/attitude_message.hpp"

#include <numbers>

#include "gyrocompass/component/alignment_state.hpp"

namespace gyrocompass::component {

Eigen::Quaterniond quaternion_nb(const Eigen::Matrix3d& R_nb) noexcept {
  Eigen::Quaterniond q(R_nb);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return q;
}

Eigen::Matrix3d rotation_nb(const gyrocompass_Attitude& attitude) noexcept {
  Eigen::Quaterniond q(attitude.q_nb_w, attitude.q_nb_x, attitude.q_nb_y, attitude.q_nb_z);
  return q.normalized().toRotationMatrix();
}

gyrocompass_Attitude make_attitude(const estimator::AlignmentSolution& solution,
                                   const std::string& sensor_id,
                                   const gyrocompass_Time& stamp) noexcept {
  gyrocompass_Attitude msg{};
  msg.sensor_id = const_cast<char*>(sensor_id.c_str());  // Cyclone only reads it
  msg.stamp = stamp;
  msg.state = to_idl_state(solution.state);
  if (solution.attitude_valid) {
    msg.roll_rad = solution.attitude.roll_rad;
    msg.pitch_rad = solution.attitude.pitch_rad;
    msg.yaw_rad = solution.attitude.heading_rad;
    const Eigen::Quaterniond q = quaternion_nb(solution.attitude.R_nb);
    msg.q_nb_w = q.w();
    msg.q_nb_x = q.x();
    msg.q_nb_y = q.y();
    msg.q_nb_z = q.z();
    const Eigen::Matrix3d& cov = solution.uncertainty.covariance_rpy_rad2;
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) msg.covariance_rpy_rad2[3 * row + col] = cov(row, col);
    }
  } else {
    msg.q_nb_w = 1.0;
    constexpr double kNoInformation_rad2 = std::numbers::pi * std::numbers::pi;
    msg.covariance_rpy_rad2[0] = kNoInformation_rad2;
    msg.covariance_rpy_rad2[4] = kNoInformation_rad2;
    msg.covariance_rpy_rad2[8] = kNoInformation_rad2;
  }
  return msg;
}

}  // namespace gyrocompass::component
