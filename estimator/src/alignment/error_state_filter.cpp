#include "gyrocompass/estimator/alignment/error_state_filter.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace gyrocompass::estimator {

void ErrorStateFilter::reset(const StateMatrix& P0) noexcept {
  p_ = P0;
  x_.setZero();
  last_nis_ = 0.0;
}

void ErrorStateFilter::propagate(const StateMatrix& Phi, const StateMatrix& Qd) noexcept {
  x_ = Phi * x_;
  p_ = Phi * p_ * Phi.transpose() + Qd;
  p_ = 0.5 * (p_ + p_.transpose()).eval();
}

bool ErrorStateFilter::update(const Eigen::Vector3d& z, const Matrix3x15& H,
                              const Eigen::Matrix3d& R, double gate) noexcept {
  const Eigen::Vector3d innovation = z - H * x_;
  const Eigen::Matrix<double, ErrorState::kSize, 3> PHt = p_ * H.transpose();
  const Eigen::Matrix3d S = H * PHt + R;
  const Eigen::LLT<Eigen::Matrix3d> llt(S);
  if (llt.info() != Eigen::Success) return false;
  last_nis_ = innovation.dot(llt.solve(innovation));
  if (!std::isfinite(last_nis_) || (gate > 0.0 && last_nis_ > gate)) return false;
  const Eigen::Matrix<double, ErrorState::kSize, 3> K = llt.solve(PHt.transpose()).transpose();
  x_ += K * innovation;
  const StateMatrix I_KH = StateMatrix::Identity() - K * H;
  p_ = I_KH * p_ * I_KH.transpose() + K * R * K.transpose();
  p_ = 0.5 * (p_ + p_.transpose()).eval();
  return true;
}

bool ErrorStateFilter::update(double z, const Eigen::Matrix<double, 1, ErrorState::kSize>& h,
                              double r, double gate) noexcept {
  const double innovation = z - h.dot(x_);
  const StateVector Pht = p_ * h.transpose();
  const double s = h.dot(Pht) + r;
  if (!(s > 0.0) || !std::isfinite(s)) return false;
  last_nis_ = innovation * innovation / s;
  if (!std::isfinite(last_nis_) || (gate > 0.0 && last_nis_ > gate)) return false;
  const StateVector k = Pht / s;
  x_ += k * innovation;
  const StateMatrix I_KH = StateMatrix::Identity() - k * h;
  p_ = I_KH * p_ * I_KH.transpose() + (k * k.transpose()) * r;
  p_ = 0.5 * (p_ + p_.transpose()).eval();
  return true;
}

}  // namespace gyrocompass::estimator
