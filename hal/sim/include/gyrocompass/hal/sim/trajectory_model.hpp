#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "gyrocompass/hal/sim/trajectory.hpp"

namespace gyrocompass::hal::sim {

/// Evaluates a Trajectory in closed form: attitude, body rate and angular acceleration from the
/// analytic Euler-angle derivatives, and the IMU point (centre + R_nb * lever arm) with its
/// velocity and acceleration, including the centripetal omega x (omega x r) and tangential
/// alpha x r terms. Without travel (Trajectory::travels() false) all with respect to the
/// local-level NED frame at the fixed position. With travel, R_nb, the velocity and the
/// acceleration are those in the local-level NED frame that moves with the vehicle (so the
/// IncrementGenerator adds the transport rate), and position_n_m is the integral of the NED
/// velocity from the origin (north and east: distance travelled along the local axes; down:
/// minus the height change). The centre's velocity is u(t) (cos psi, sin psi, 0) + current +
/// the depth and oscillation rates; its horizontal surge displacement, the integral of
/// u (cos psi, sin psi), is computed by 5-point Gauss-Legendre on cells of at most 0.25 s split
/// at every start and end of a turn or speed change (smooth pieces: error far below 1e-9 m),
/// cached as it is first reached (thread-safe; copies share the cache).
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
  struct SurgeTrack;
  /// Integral of u (cos psi, sin psi) over [a_s, b_s], a_s <= b_s, split at the kinks.
  [[nodiscard]] Eigen::Vector2d surge_integral(double a_s, double b_s) const noexcept;
  [[nodiscard]] Eigen::Vector2d surge_displacement_m(double t_s) const noexcept;

  Trajectory trajectory_;
  bool surges_ = false;          // the forward speed is not always zero
  double cell_s_ = 0.25;         // surge integration cell
  std::vector<double> kinks_s_;  // sorted starts and ends of turns and speed changes
  std::shared_ptr<SurgeTrack> track_;
};

}  // namespace gyrocompass::hal::sim
