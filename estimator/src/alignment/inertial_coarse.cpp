#include "gyrocompass/estimator/alignment/inertial_coarse.hpp"

#include <Eigen/SVD>

namespace gyrocompass::estimator {
namespace {

// Fewer fitted points than this (steps) give no answer.
constexpr int kMinTerms = 20;

}  // namespace

Eigen::Matrix3d InertialCoarseAligner::earth_turn(double t_s) const noexcept {
  // NED at time t, seen from the NED of t = 0 frozen in inertial space: turned by the earth rate.
  return quaternion_from_rotation_vector(earth_.omega_ie_n_rad_s() * t_s).toRotationMatrix();
}

void InertialCoarseAligner::add(const StepIncrement& step, const Eigen::Vector3d& gyro_bias_rad_s,
                                const Eigen::Vector3d& accel_bias_m_s2) noexcept {
  const double dt = step.dt_s;
  if (!(dt > 0.0)) return;
  const Eigen::Vector3d dv_b = q_b0b_ * (step.dv_m_s - accel_bias_m_s2 * dt);
  q_b0b_ = q_b0b_ * step.dq * quaternion_from_rotation_vector(-gyro_bias_rad_s * dt);
  q_b0b_.normalize();
  const Eigen::Vector3d v_b0_old = v_b0_;
  v_b0_ += dv_b;
  p_b0_ += 0.5 * (v_b0_old + v_b0_) * dt;
  // A body at rest on the earth feels -g in NED; in n0 that turns with the earth.
  const Eigen::Vector3d f_n0 = earth_turn(t_s_ + 0.5 * dt) * (-earth_.gravity_n_m_s2());
  const Eigen::Vector3d v_n0_old = v_n0_;
  v_n0_ += f_n0 * dt;
  p_n0_ += 0.5 * (v_n0_old + v_n0_) * dt;
  t_s_ += dt;
  sum_nb_ += p_n0_ * p_b0_.transpose();
  sum_n_ += p_n0_;
  sum_nt_ += p_n0_ * t_s_;
  sum_b_ += p_b0_;
  sum_bt_ += p_b0_ * t_s_;
  sum_t_ += t_s_;
  sum_tt_ += t_s_ * t_s_;
  ++terms_;
}

std::optional<Eigen::Matrix3d> InertialCoarseAligner::initial_attitude() const noexcept {
  if (terms_ < kMinTerms) return std::nullopt;
  // Cross-covariance of n and b after removing from each its least-squares fit on [1, t].
  Eigen::Matrix2d G;
  G << static_cast<double>(terms_), sum_t_, sum_t_, sum_tt_;
  Eigen::Matrix<double, 3, 2> N;
  N << sum_n_, sum_nt_;
  Eigen::Matrix<double, 3, 2> Bt;
  Bt << sum_b_, sum_bt_;
  const Eigen::Matrix3d B = sum_nb_ - N * G.inverse() * Bt.transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(B, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d& U = svd.matrixU();
  const Eigen::Matrix3d& V = svd.matrixV();
  Eigen::Vector3d d(1.0, 1.0, (U * V.transpose()).determinant() < 0.0 ? -1.0 : 1.0);
  const Eigen::Matrix3d C = U * d.asDiagonal() * V.transpose();
  if (!C.allFinite()) return std::nullopt;
  return C;  // C_n0b0 = C_nb at t = 0
}

std::optional<Eigen::Matrix3d> InertialCoarseAligner::current_attitude() const noexcept {
  const auto C0 = initial_attitude();
  if (!C0) return std::nullopt;
  return earth_turn(t_s_).transpose() * (*C0) * q_b0b_.toRotationMatrix();
}

void InertialCoarseAligner::reset() noexcept { *this = InertialCoarseAligner(earth_); }

}  // namespace gyrocompass::estimator
