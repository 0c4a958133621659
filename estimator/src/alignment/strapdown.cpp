#include "gyrocompass/estimator/alignment/strapdown.hpp"

#include <cmath>

namespace gyrocompass::estimator {

Eigen::Quaterniond quaternion_from_rotation_vector(const Eigen::Vector3d& v) noexcept {
  const double angle = v.norm();
  if (angle < 1e-6) {
    // exp(v/2) to second order; renormalised so that it stays a unit quaternion.
    Eigen::Quaterniond q(1.0 - angle * angle / 8.0, 0.5 * v.x(), 0.5 * v.y(), 0.5 * v.z());
    q.normalize();
    return q;
  }
  const double s = std::sin(0.5 * angle) / angle;
  return {std::cos(0.5 * angle), s * v.x(), s * v.y(), s * v.z()};
}

Eigen::Matrix3d skew(const Eigen::Vector3d& a) noexcept {
  Eigen::Matrix3d m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

void StepAccumulator::add(const Eigen::Vector3d& dtheta_rad, const Eigen::Vector3d& dv_m_s,
                          double dt_s, std::int64_t t_ns) noexcept {
  // The increment of the sample itself: rotation-compensated velocity (dtheta x dv / 2) and,
  // with the previous sample, the coning and sculling terms.
  Eigen::Vector3d alpha = dtheta_rad;
  Eigen::Vector3d dv = dv_m_s + 0.5 * dtheta_rad.cross(dv_m_s);
  if (have_prev_) {
    alpha += prev_dtheta_.cross(dtheta_rad) / 12.0;
    dv += (prev_dtheta_.cross(dv_m_s) + prev_dv_.cross(dtheta_rad)) / 12.0;
  }
  step_.dv_m_s += start_from_body_ * dv;
  step_.dq = step_.dq * quaternion_from_rotation_vector(alpha);
  start_from_body_ = step_.dq.toRotationMatrix();
  step_.gyro_sum_rad += dtheta_rad;
  step_.accel_sum_m_s += dv_m_s;
  step_.dt_s += dt_s;
  step_.t_end_ns = t_ns;
  ++step_.samples;
  prev_dtheta_ = dtheta_rad;
  prev_dv_ = dv_m_s;
  have_prev_ = true;
}

StepIncrement StepAccumulator::take() noexcept {
  StepIncrement out = step_;
  out.dq.normalize();
  step_ = StepIncrement{};
  start_from_body_.setIdentity();
  return out;
}

void StepAccumulator::reset() noexcept {
  step_ = StepIncrement{};
  start_from_body_.setIdentity();
  have_prev_ = false;
}

Eigen::Vector3d StrapdownState::propagate(const StepIncrement& step,
                                          const Eigen::Vector3d& gyro_bias_rad_s,
                                          const Eigen::Vector3d& accel_bias_m_s2,
                                          const Eigen::Vector3d& omega_ie_n_rad_s,
                                          const Eigen::Vector3d& gravity_n_m_s2,
                                          const Eigen::Vector3d& omega_en_n_rad_s) noexcept {
  const double dt = step.dt_s;
  const Eigen::Matrix3d C_nb = q_nb.toRotationMatrix();
  const Eigen::Vector3d dv_b = step.dv_m_s - accel_bias_m_s2 * dt;
  const Eigen::Vector3d omega_in = omega_ie_n_rad_s + omega_en_n_rad_s;
  // NED turns by zeta = omega_in dt during the step: the increment is resolved at mid-step.
  const Eigen::Vector3d zeta = omega_in * dt;
  const Eigen::Vector3d dv_start_n = C_nb * dv_b;
  const Eigen::Vector3d dv_f_n = dv_start_n - 0.5 * zeta.cross(dv_start_n);
  const Eigen::Vector3d v_old = v_n_m_s;
  v_n_m_s +=
      dv_f_n + (gravity_n_m_s2 - (2.0 * omega_ie_n_rad_s + omega_en_n_rad_s).cross(v_n_m_s)) * dt;
  p_n_m += 0.5 * (v_old + v_n_m_s) * dt;
  const Eigen::Quaterniond dq = step.dq * quaternion_from_rotation_vector(-gyro_bias_rad_s * dt);
  q_nb = quaternion_from_rotation_vector(-omega_in * dt) * q_nb * dq;
  q_nb.normalize();
  return dt > 0.0 ? Eigen::Vector3d(dv_f_n / dt) : Eigen::Vector3d::Zero();
}

}  // namespace gyrocompass::estimator
