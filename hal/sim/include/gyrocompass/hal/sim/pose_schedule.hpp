#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "gyrocompass/hal/sim/sim_config.hpp"

namespace gyrocompass::hal::sim {

/// The attitude history of a simulated recording: holds and rotations between them.
///
/// A single-pose SimConfig is one hold of duration_s (unlimited when 0). With poses, pose 0 is
/// held from t = 0 for its hold_s; then, for every further pose, a transition of transition_s
/// rotates the IMU from the previous attitude into the next one, which is held for hold_s.
/// A transition turns about one body-fixed axis (the rotation vector phi_b of
/// R_prev^T R_next, the shortest way round) with a smooth profile
///   R_nb(t) = R_prev Exp(s(u) phi_b),  s(u) = (1 - cos(pi u)) / 2,  u = (t - t0) / transition_s,
/// so the body rate relative to NED, omega_nb_b = ds/dt phi_b, starts and ends at zero.
/// The IMU turns about its own centre (no lever arm). Past the end the last pose is held.
class PoseSchedule {
 public:
  /// One interval of the schedule.
  struct Segment {
    double t_start_s = 0.0;
    double t_end_s = 0.0;  ///< t_start_s + length (infinity for an unlimited single pose)
    bool moving = false;   ///< a transition (true) or a hold (false)
    std::size_t pose = 0;  ///< index of the pose held, or of the pose rotated into
    Eigen::Matrix3d R_nb_start = Eigen::Matrix3d::Identity();  ///< attitude at t_start_s
    Eigen::Vector3d phi_b = Eigen::Vector3d::Zero();  ///< rotation of a transition [rad], body
  };

  /// Kinematic state at one instant.
  struct State {
    Eigen::Matrix3d R_nb = Eigen::Matrix3d::Identity();          ///< body -> NED
    Eigen::Vector3d omega_nb_b_rad_s = Eigen::Vector3d::Zero();  ///< body rate w.r.t. NED, body
    bool moving = false;
    std::size_t pose = 0;
  };

  /// Does not validate `config` (see validate()).
  explicit PoseSchedule(const SimConfig& config);

  /// Total length [s] (= schedule_duration_s(config); infinity for an unlimited single pose).
  [[nodiscard]] double duration_s() const noexcept { return duration_s_; }
  [[nodiscard]] const std::vector<Segment>& segments() const noexcept { return segments_; }
  /// Number of poses (1 for a single-pose config).
  [[nodiscard]] std::size_t pose_count() const noexcept { return pose_attitudes_.size(); }
  /// Attitude of pose `i` (body -> NED).
  [[nodiscard]] const Eigen::Matrix3d& pose_attitude(std::size_t i) const {
    return pose_attitudes_.at(i);
  }
  /// The hold segment of pose `i`.
  [[nodiscard]] const Segment& hold_of(std::size_t i) const {
    return segments_.at(hold_index_.at(i));
  }

  /// State at time t_s >= 0. `hint` is a segment index to start the search from (keep one per
  /// reader, initialised to 0, for O(1) sequential access); it is updated.
  [[nodiscard]] State at(double t_s, std::size_t& hint) const noexcept;

 private:
  std::vector<Segment> segments_;
  std::vector<Eigen::Matrix3d> pose_attitudes_;
  std::vector<std::size_t> hold_index_;
  double duration_s_ = 0.0;
};

/// Body -> NED from ZYX Euler angles in degrees (heading about down, pitch, roll).
[[nodiscard]] Eigen::Matrix3d attitude_from_euler_deg(double heading_deg, double pitch_deg,
                                                      double roll_deg);

}  // namespace gyrocompass::hal::sim
