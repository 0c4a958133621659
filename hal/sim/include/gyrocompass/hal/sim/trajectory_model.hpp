#pragma once

#include <Eigen/Core>

#include "gyrocompass/hal/sim/trajectory.hpp"

namespace gyrocompass::hal::sim {

/// Evaluates a Trajectory in closed form: attitude, body rate and angular acceleration from the
/// analytic Euler-angle derivatives, and the IMU point (centre + R_nb * lever arm) with its
/// velocity and acceleration, including the centripetal omega x (omega x r) and tangential
/// alpha x r terms. All with respect to the local-level NED frame at the fixed position.
class TrajectoryModel {
 public:
  struct State {
    Eigen::Matrix3d R_nb = Eigen::Matrix3d::Identity();           ///< body -> NED
    Eigen::Vector3d omega_nb_b_rad_s = Eigen::Vector3d::Zero();   ///< body rate w.r.t. NED
    Eigen::Vector3d alpha_nb_b_rad_s2 = Eigen::Vector3d::Zero();  ///< its time derivative
    Eigen::Vector3d position_n_m = Eigen::Vector3d::Zero();       ///< IMU point, NED [m]
    Eigen::Vector3d velocity_n_m_s = Eigen::Vector3d::Zero();
    Eigen::Vector3d accel_n_m_s2 = Eigen::Vector3d::Zero();
    double heading_deg = 0.0;  ///< unwrapped (turns may take it past 360)
    double pitch_deg = 0.0;
    double roll_deg = 0.0;
  };

  /// Throws SourceError if the trajectory is invalid (see validate()).
  explicit TrajectoryModel(Trajectory trajectory);

  /// The state at time t_s [s] (t = 0 is the start of the recording). Never throws.
  [[nodiscard]] State at(double t_s) const noexcept;

  [[nodiscard]] const Trajectory& trajectory() const noexcept { return trajectory_; }

 private:
  Trajectory trajectory_;
};

}  // namespace gyrocompass::hal::sim
