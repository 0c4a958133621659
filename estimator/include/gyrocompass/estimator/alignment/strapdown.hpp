#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace gyrocompass::estimator {

/// Rotation vector [rad] -> unit quaternion (exact for any angle, series below 1e-6 rad).
[[nodiscard]] Eigen::Quaterniond quaternion_from_rotation_vector(const Eigen::Vector3d& v) noexcept;

/// Skew-symmetric cross-product matrix: skew(a) * b = a x b.
[[nodiscard]] Eigen::Matrix3d skew(const Eigen::Vector3d& a) noexcept;

/// The IMU data of one strapdown step (a few milliseconds), compounded in the body frame of the
/// step's start. The increments are raw (no bias removed): the bias is taken off per step by
/// the user, so that a step can be replayed with a better bias estimate.
struct StepIncrement {
  /// Rotation of the body over the step: maps end-of-step body vectors to start-of-step body.
  Eigen::Quaterniond dq = Eigen::Quaterniond::Identity();
  /// Velocity increment of the specific force over the step, start-of-step body axes [m/s],
  /// rotation and sculling compensated.
  Eigen::Vector3d dv_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_sum_rad = Eigen::Vector3d::Zero();   ///< plain sum of angle increments
  Eigen::Vector3d accel_sum_m_s = Eigen::Vector3d::Zero();  ///< plain sum of velocity increments
  std::uint32_t samples = 0;                                ///< samples in the step
  double dt_s = 0.0;                                        ///< duration [s]
  std::int64_t t_end_ns = 0;                                ///< device time of the last sample [ns]
};

/// Builds StepIncrements from IMU samples: per sample, the two-sample coning correction of the
/// rotation vector (alpha = dtheta + dtheta_prev x dtheta / 12) and the rotation + sculling
/// correction of the velocity increment (dv + dtheta x dv / 2 + (dtheta_prev x dv +
/// dv_prev x dtheta) / 12), compounded into the step's start frame. noexcept, no allocation.
class StepAccumulator {
 public:
  /// Adds one sample: angle and velocity increments over its period dt_s (> 0).
  void add(const Eigen::Vector3d& dtheta_rad, const Eigen::Vector3d& dv_m_s, double dt_s,
           std::int64_t t_ns) noexcept;
  [[nodiscard]] std::uint32_t samples() const noexcept { return step_.samples; }
  /// Returns the step built so far and starts the next one (the previous sample is kept for
  /// the coning and sculling terms across the boundary).
  [[nodiscard]] StepIncrement take() noexcept;
  /// Forgets everything, including the previous sample (after a data gap).
  void reset() noexcept;

 private:
  StepIncrement step_;
  Eigen::Matrix3d start_from_body_ = Eigen::Matrix3d::Identity();  // current body -> step start
  Eigen::Vector3d prev_dtheta_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d prev_dv_ = Eigen::Vector3d::Zero();
  bool have_prev_ = false;
};

/// Attitude, velocity and position of a strapdown navigator in the local NED frame, driven by
/// steps with the biases taken off. The navigation frame turns at omega_in = omega_ie +
/// omega_en: the transport rate omega_en is given when the velocity is known (DVL aiding) and
/// zero for a base that does not travel. Position is relative to a start point [m]; the
/// latitude of the earth model is not moved with it (1 km changes the earth rate by 1e-4 of
/// itself at 49 deg).
struct StrapdownState {
  Eigen::Quaterniond q_nb = Eigen::Quaterniond::Identity();  ///< body -> NED
  Eigen::Vector3d v_n_m_s = Eigen::Vector3d::Zero();         ///< velocity, NED [m/s]
  Eigen::Vector3d p_n_m = Eigen::Vector3d::Zero();           ///< position from the anchor [m]

  /// One step: q_nb <- exp(-omega_in dt) q_nb dq; v += (I - [zeta x] / 2) C_nb dv +
  /// (g - (2 omega_ie + omega_en) x v) dt with zeta = omega_in dt;
  /// p += mean v dt. The biases are removed first (dq * exp(-b_g dt), dv - b_a dt).
  /// Returns the specific force in NED over the step [m/s^2] (for the error model).
  Eigen::Vector3d propagate(
      const StepIncrement& step, const Eigen::Vector3d& gyro_bias_rad_s,
      const Eigen::Vector3d& accel_bias_m_s2, const Eigen::Vector3d& omega_ie_n_rad_s,
      const Eigen::Vector3d& gravity_n_m_s2,
      const Eigen::Vector3d& omega_en_n_rad_s = Eigen::Vector3d::Zero()) noexcept;
};

}  // namespace gyrocompass::estimator
