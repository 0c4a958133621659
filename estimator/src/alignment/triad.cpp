#include "gyrocompass/estimator/alignment/triad.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "gyrocompass/common/units.hpp"

namespace gyrocompass::estimator {
namespace {

// Below this |cos(pitch)| the ZYX decomposition is gimbal-locked: only heading -/+ roll is
// observable (a rounding of 1e-16 in R moves heading alone by 1e-16 / cos(pitch)), so the
// rotation about the vertical is reported as heading and roll is 0.
constexpr double kGimbalLockCosPitch = 1.0e-10;
// |down x earth-rate direction| below this: the two vectors are parallel (pole) and east is
// undefined.
constexpr double kMinCrossNorm = 1.0e-9;

bool all_finite(const Eigen::Vector3d& v) noexcept { return v.allFinite(); }

}  // namespace

Attitude attitude_from_rotation(const Eigen::Matrix3d& R_nb) noexcept {
  // R_nb = Rz(heading) * Ry(pitch) * Rx(roll):
  //   first column = cos(pitch) * (cos(heading), sin(heading), -tan(pitch)),
  //   R(2,1) = cos(pitch) sin(roll), R(2,2) = cos(pitch) cos(roll).
  // Away from +-90 deg pitch the angles below equal heading = atan2(R10, R00),
  // pitch = -asin(R20) and roll = atan2(R21, R22). They are computed in forms that stay exact
  // near +-90 deg: pitch by atan2 (asin loses half of the digits there) and roll from
  // Rx(roll) = Ry(pitch)^T Rz(heading)^T R, so that any rounding in heading is absorbed by roll
  // and the angles always reproduce R.
  Attitude att;
  att.R_nb = R_nb;
  const double cos_pitch = std::hypot(R_nb(0, 0), R_nb(1, 0));
  double heading = 0.0;
  if (cos_pitch > kGimbalLockCosPitch) {
    heading = std::atan2(R_nb(1, 0), R_nb(0, 0));
  } else {
    // Gimbal lock: R(0,1) = -sin(heading -/+ roll), R(1,1) = cos(heading -/+ roll); the whole
    // rotation about the vertical is reported as heading and roll comes out as 0.
    heading = std::atan2(-R_nb(0, 1), R_nb(1, 1));
  }
  const double pitch = std::atan2(-R_nb(2, 0), cos_pitch);
  if (cos_pitch > kGimbalLockCosPitch) {
    const double ch = std::cos(heading);
    const double sh = std::sin(heading);
    const double cp = std::cos(pitch);
    const double sp = std::sin(pitch);
    // Column 1 of Ry^T Rz^T R = (0, cos(roll), sin(roll)).
    const double m01 = ch * R_nb(0, 1) + sh * R_nb(1, 1);
    const double m11 = -sh * R_nb(0, 1) + ch * R_nb(1, 1);
    att.roll_rad = std::atan2(sp * m01 + cp * R_nb(2, 1), m11);
    if (att.roll_rad == -std::numbers::pi) {
      att.roll_rad = std::numbers::pi;  // the documented range is (-pi, pi]
    }
  } else {
    att.roll_rad = 0.0;
  }
  att.pitch_rad = pitch;
  att.heading_rad = common::wrap_two_pi(heading);
  return att;
}

Eigen::Matrix3d rotation_from_euler(double roll_rad, double pitch_rad,
                                    double heading_rad) noexcept {
  const double cr = std::cos(roll_rad);
  const double sr = std::sin(roll_rad);
  const double cp = std::cos(pitch_rad);
  const double sp = std::sin(pitch_rad);
  const double ch = std::cos(heading_rad);
  const double sh = std::sin(heading_rad);
  Eigen::Matrix3d R;
  R << ch * cp, ch * sp * sr - sh * cr, ch * sp * cr + sh * sr,  //
      sh * cp, sh * sp * sr + ch * cr, sh * sp * cr - ch * sr,   //
      -sp, cp * sr, cp * cr;
  return R;
}

namespace {

/// Columns: the TRIAD frame (x = north-like, y = east-like, z = down) built from a specific force
/// and an angular rate, in the coordinates those vectors are given in.
std::optional<Eigen::Matrix3d> triad_frame(const Eigen::Vector3d& specific_force,
                                           const Eigen::Vector3d& rate) noexcept {
  if (!all_finite(specific_force) || !all_finite(rate)) {
    return std::nullopt;
  }
  const double force_norm = specific_force.norm();
  const double rate_norm = rate.norm();
  if (!(force_norm > 0.0) || !(rate_norm > 0.0)) {
    return std::nullopt;
  }
  // Eq. 1: a static accelerometer measures the reaction to gravity, pointing up.
  const Eigen::Vector3d down = -specific_force / force_norm;
  // Eq. 2 (normalised): east is perpendicular to both down and the earth axis.
  const Eigen::Vector3d east_raw = down.cross(rate / rate_norm);
  const double east_norm = east_raw.norm();
  if (!(east_norm > kMinCrossNorm)) {
    return std::nullopt;
  }
  const Eigen::Vector3d east = east_raw / east_norm;
  // Eq. 3: north completes the right-handed triad; unit by construction (east _|_ down).
  Eigen::Matrix3d frame;
  frame.col(0) = east.cross(down);
  frame.col(1) = east;
  frame.col(2) = down;
  return frame;
}

}  // namespace

std::optional<Attitude> triad_attitude(const Eigen::Vector3d& accel_mean_m_s2,
                                       const Eigen::Vector3d& gyro_mean_rad_s) noexcept {
  // R_n^b = [x y z] has the NED axes in body coordinates as columns (NED -> body);
  // its transpose maps body -> NED.
  const auto R_bn = triad_frame(accel_mean_m_s2, gyro_mean_rad_s);
  if (!R_bn) {
    return std::nullopt;
  }
  return attitude_from_rotation(R_bn->transpose());
}

std::optional<Attitude> triad_attitude(const Eigen::Vector3d& accel_mean_m_s2,
                                       const Eigen::Vector3d& gyro_mean_rad_s,
                                       const Eigen::Vector3d& gravity_n_m_s2,
                                       const Eigen::Vector3d& omega_ie_n_rad_s) noexcept {
  // The same frame built in body and in NED coordinates: R_nb * frame_b = frame_n.
  const auto frame_b = triad_frame(accel_mean_m_s2, gyro_mean_rad_s);
  const auto frame_n = triad_frame(-gravity_n_m_s2, omega_ie_n_rad_s);
  if (!frame_b || !frame_n) {
    return std::nullopt;
  }
  return attitude_from_rotation(*frame_n * frame_b->transpose());
}

}  // namespace gyrocompass::estimator
