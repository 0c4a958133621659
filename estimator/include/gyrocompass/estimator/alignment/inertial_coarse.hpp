#pragma once

#include <Eigen/Core>
#include <optional>

#include "gyrocompass/estimator/alignment/strapdown.hpp"
#include "gyrocompass/estimator/earth_model.hpp"

namespace gyrocompass::estimator {

/// Coarse alignment that does not care about angular motion (the inertial-frame method):
/// the gyros track the body against the body's own attitude at the start, frozen in inertial
/// space (frame b0); the specific force is integrated twice in b0. At a fixed place the same
/// integrals in the start NED frame frozen in inertial space (n0) follow from gravity and the
/// earth's rotation alone. Fitting one to the other (Wahba, SVD) gives C_n0b0, and the attitude
/// at any time is C_nb(t) = earth_turn(t)^T C_n0b0 C_b0b(t).
/// The IMU's velocity and position at the start are unknown (a heaving base moves), so the fit
/// is made to the position integrals with a constant and a linear term in t removed from both
/// (least squares on [1, t], then Kabsch/Wahba by SVD). Sway, heave and a lever arm then add
/// only bounded position to the integrals, while the gravity part grows with t^3, so their
/// effect shrinks with time.
class InertialCoarseAligner {
 public:
  explicit InertialCoarseAligner(const EarthModel& earth) : earth_(earth) {}

  /// One step, biases removed with the given prior.
  void add(const StepIncrement& step, const Eigen::Vector3d& gyro_bias_rad_s,
           const Eigen::Vector3d& accel_bias_m_s2) noexcept;
  /// Body -> NED at the start of the first step, nullopt before enough data.
  [[nodiscard]] std::optional<Eigen::Matrix3d> initial_attitude() const noexcept;
  /// Body -> NED at the end of the last step.
  [[nodiscard]] std::optional<Eigen::Matrix3d> current_attitude() const noexcept;
  [[nodiscard]] double elapsed_s() const noexcept { return t_s_; }
  void reset() noexcept;

 private:
  [[nodiscard]] Eigen::Matrix3d earth_turn(double t_s) const noexcept;

  EarthModel earth_;
  Eigen::Quaterniond q_b0b_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v_b0_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_b0_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_n0_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_n0_ = Eigen::Vector3d::Zero();
  // Sums for the fit: n = p_n0, b = p_b0 at each step time t.
  Eigen::Matrix3d sum_nb_ = Eigen::Matrix3d::Zero();
  Eigen::Vector3d sum_n_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_nt_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_b_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_bt_ = Eigen::Vector3d::Zero();
  double sum_t_ = 0.0;
  double sum_tt_ = 0.0;
  double t_s_ = 0.0;
  int terms_ = 0;
};

}  // namespace gyrocompass::estimator
