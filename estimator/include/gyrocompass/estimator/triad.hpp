#pragma once

#include <Eigen/Core>
#include <optional>

namespace gyrocompass::estimator {

/// Attitude of the body (IMU case axes) in NED.
struct Attitude {
  Eigen::Matrix3d R_nb = Eigen::Matrix3d::Identity();  ///< maps body vectors to NED
  double roll_rad = 0.0;     ///< ZYX Euler roll [rad], (-pi, pi]
  double pitch_rad = 0.0;    ///< ZYX Euler pitch [rad], [-pi/2, pi/2]
  double heading_rad = 0.0;  ///< ZYX Euler yaw = true heading of body x [rad], [0, 2*pi)
};

/// Euler angles (ZYX: heading, pitch, roll) of a body->NED rotation; heading wrapped to [0, 2pi).
[[nodiscard]] Attitude attitude_from_rotation(const Eigen::Matrix3d& R_nb) noexcept;

/// Body->NED rotation from ZYX Euler angles [rad].
[[nodiscard]] Eigen::Matrix3d rotation_from_euler(double roll_rad, double pitch_rad,
                                                  double heading_rad) noexcept;

/// Paper Eq. 1-3 (TRIAD): down from the mean specific force, east = down x earth rate, north =
/// east x down. Inputs are body-frame means of a static IMU [m/s^2], [rad/s].
/// nullopt when either vector is zero or they are parallel (at a pole, or no data).
[[nodiscard]] std::optional<Attitude> triad_attitude(const Eigen::Vector3d& accel_mean_m_s2,
                                                     const Eigen::Vector3d& gyro_mean_rad_s) noexcept;

}  // namespace gyrocompass::estimator
