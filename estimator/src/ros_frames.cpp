#include "gyrocompass/estimator/ros_frames.hpp"

#include <cmath>
#include <numbers>

namespace gyrocompass::estimator {

Eigen::Matrix3d C_enu_ned() noexcept {
  Eigen::Matrix3d c;
  c << 0.0, 1.0, 0.0,  //
      1.0, 0.0, 0.0,   //
      0.0, 0.0, -1.0;
  return c;
}

Eigen::Matrix3d C_flu_frd() noexcept { return Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal(); }

Eigen::Matrix3d R_enu_flu_from_R_nb(const Eigen::Matrix3d& R_nb) noexcept {
  return C_enu_ned() * R_nb * C_flu_frd().transpose();
}

Eigen::Matrix3d R_nb_from_R_enu_flu(const Eigen::Matrix3d& R_enu_flu) noexcept {
  return C_enu_ned().transpose() * R_enu_flu * C_flu_frd();
}

Eigen::Quaterniond q_enu_flu_from_R_nb(const Eigen::Matrix3d& R_nb) noexcept {
  Eigen::Quaterniond q(R_enu_flu_from_R_nb(R_nb));
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return q;
}

Eigen::Vector3d flu_from_frd(const Eigen::Vector3d& v_frd) noexcept { return C_flu_frd() * v_frd; }

Eigen::Vector3d frd_from_flu(const Eigen::Vector3d& v_flu) noexcept {
  return C_flu_frd().transpose() * v_flu;
}

double enu_yaw_from_heading_rad(double heading_rad) noexcept {
  constexpr double kPi = std::numbers::pi;
  double yaw = std::remainder(kPi / 2.0 - heading_rad, 2.0 * kPi);  // [-pi, pi]
  if (yaw <= -kPi) yaw += 2.0 * kPi;
  return yaw;
}

Eigen::Matrix3d rpy_covariance_enu_flu_from_ned_frd(
    const Eigen::Matrix3d& covariance_rpy_ned_frd_rad2) noexcept {
  const Eigen::Matrix3d J = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  return J * covariance_rpy_ned_frd_rad2 * J.transpose();
}

}  // namespace gyrocompass::estimator
