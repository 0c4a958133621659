#pragma once

#include <Eigen/Core>
#include <optional>

namespace gyrocompass::estimator {

/// Attitude of the body (IMU case axes) in NED.
struct Attitude {
  /// Maps body vectors to NED.
  Eigen::Matrix3d R_nb = Eigen::Matrix3d::Identity();
  double roll_rad = 0.0;     ///< ZYX Euler roll [rad], (-pi, pi]
  double pitch_rad = 0.0;    ///< ZYX Euler pitch [rad], [-pi/2, pi/2]
  double heading_rad = 0.0;  ///< ZYX Euler yaw = true heading of body x [rad], [0, 2*pi)
};

/// Euler angles (ZYX: heading, pitch, roll) of a body->NED rotation; heading wrapped to [0, 2pi).
/// Exact at any attitude: at pitch +-90 deg (gimbal lock) roll is 0 and the whole rotation about
/// the vertical is reported as heading; the angles always reproduce R_nb.
[[nodiscard]] Attitude attitude_from_rotation(const Eigen::Matrix3d& R_nb) noexcept;

/// Body->NED rotation from ZYX Euler angles [rad].
[[nodiscard]] Eigen::Matrix3d rotation_from_euler(double roll_rad, double pitch_rad,
                                                  double heading_rad) noexcept;

/// Paper Eq. 1-3 (TRIAD): down (the plumb line) from the mean specific force, east = down x earth
/// rate, north = east x down. Inputs are body-frame means of a static IMU [m/s^2], [rad/s]. nullopt
/// when either vector is zero or they are parallel (at a pole, or no data).
[[nodiscard]] std::optional<Attitude> triad_attitude(
    const Eigen::Vector3d& accel_mean_m_s2, const Eigen::Vector3d& gyro_mean_rad_s) noexcept;

/// TRIAD against reference vectors in NED (e.g. EarthModel::gravity_n_m_s2() and
/// omega_ie_n_rad_s()): R_nb maps the frame built from the body vectors onto the same frame built
/// from the references. With g_n = (0, 0, g) it equals the two-argument form; above the
/// ellipsoid normal gravity tilts north-south (about 8e-7 rad per km of height), which this form
/// accounts for, so that the attitude is relative to geodetic NED and not to the plumb line.
/// nullopt as above, or when the references are zero or parallel.
[[nodiscard]] std::optional<Attitude> triad_attitude(
    const Eigen::Vector3d& accel_mean_m_s2, const Eigen::Vector3d& gyro_mean_rad_s,
    const Eigen::Vector3d& gravity_n_m_s2, const Eigen::Vector3d& omega_ie_n_rad_s) noexcept;

}  // namespace gyrocompass::estimator
