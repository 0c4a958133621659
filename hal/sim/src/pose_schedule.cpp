#include "gyrocompass/hal/sim/pose_schedule.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "gyrocompass/common/units.hpp"

namespace gyrocompass::hal::sim {
namespace {

using common::kRadPerDeg;

}  // namespace

Eigen::Matrix3d attitude_from_euler_deg(double heading_deg, double pitch_deg, double roll_deg) {
  return (Eigen::AngleAxisd(heading_deg * kRadPerDeg, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_deg * kRadPerDeg, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_deg * kRadPerDeg, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

PoseSchedule::PoseSchedule(const SimConfig& config) {
  if (config.poses.empty()) {
    Segment hold;
    hold.R_nb_start =
        attitude_from_euler_deg(config.heading_deg, config.pitch_deg, config.roll_deg);
    hold.t_end_s =
        config.duration_s > 0.0 ? config.duration_s : std::numeric_limits<double>::infinity();
    segments_.push_back(hold);
    pose_attitudes_.push_back(hold.R_nb_start);
    hold_index_.push_back(0);
    duration_s_ = hold.t_end_s;
    return;
  }
  double t_s = 0.0;
  for (std::size_t i = 0; i < config.poses.size(); ++i) {
    const SimPose& pose = config.poses[i];
    const Eigen::Matrix3d R_nb =
        attitude_from_euler_deg(pose.heading_deg, pose.pitch_deg, pose.roll_deg);
    if (i > 0 && pose.transition_s > 0.0) {
      Segment turn;
      turn.moving = true;
      turn.pose = i;
      turn.t_start_s = t_s;
      turn.t_end_s = t_s + pose.transition_s;
      turn.R_nb_start = pose_attitudes_.back();
      const Eigen::AngleAxisd delta(turn.R_nb_start.transpose() * R_nb);
      turn.phi_b = delta.angle() * delta.axis();
      segments_.push_back(turn);
      t_s = turn.t_end_s;
    }
    Segment hold;
    hold.pose = i;
    hold.t_start_s = t_s;
    hold.t_end_s = t_s + pose.hold_s;
    hold.R_nb_start = R_nb;
    hold_index_.push_back(segments_.size());
    segments_.push_back(hold);
    pose_attitudes_.push_back(R_nb);
    t_s = hold.t_end_s;
  }
  duration_s_ = t_s;
}

PoseSchedule::State PoseSchedule::at(double t_s, std::size_t& hint) const noexcept {
  if (hint >= segments_.size()) hint = segments_.size() - 1;
  while (hint > 0 && t_s < segments_[hint].t_start_s) --hint;
  while (hint + 1 < segments_.size() && t_s >= segments_[hint].t_end_s) ++hint;
  const Segment& seg = segments_[hint];
  State state;
  state.pose = seg.pose;
  if (!seg.moving) {
    state.R_nb = seg.R_nb_start;
    return state;
  }
  const double length_s = seg.t_end_s - seg.t_start_s;
  const double u = std::clamp((t_s - seg.t_start_s) / length_s, 0.0, 1.0);
  const double s = 0.5 * (1.0 - std::cos(std::numbers::pi * u));
  const double s_dot = 0.5 * std::numbers::pi * std::sin(std::numbers::pi * u) / length_s;
  const double angle = s * seg.phi_b.norm();
  Eigen::Matrix3d step = Eigen::Matrix3d::Identity();
  if (angle > 0.0) {
    step = Eigen::AngleAxisd(angle, seg.phi_b.normalized()).toRotationMatrix();
  }
  state.R_nb = seg.R_nb_start * step;
  state.omega_nb_b_rad_s = s_dot * seg.phi_b;
  state.moving = true;
  return state;
}

}  // namespace gyrocompass::hal::sim
