#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace gyrocompass::estimator {

/// The 18 error states of the alignment (and later navigation) filter, in this order:
/// phi (3, attitude error in NED: C_nb_est = (I - [phi x]) C_nb), w (3, invariant NED velocity
/// error w = v_est - C_nb_est C_bn v, i.e. the estimate minus the true velocity turned by the
/// attitude error; v_est - v = w + [v x] phi) [m/s], dp (3, position error, estimate minus
/// truth) [m], dbg (3, gyro bias left in the
/// compensated gyro, truth minus estimate) [rad/s], dba (3, accelerometer bias left) [m/s^2],
/// dl (3, lever arm from the centre of rotation to the IMU, body axes, estimate minus truth) [m].
struct ErrorState {
  static constexpr int kPhi = 0;
  static constexpr int kVel = 3;
  static constexpr int kPos = 6;
  static constexpr int kGyroBias = 9;
  static constexpr int kAccelBias = 12;
  static constexpr int kLever = 15;
  static constexpr int kSize = 18;
};

using StateVector = Eigen::Matrix<double, ErrorState::kSize, 1>;
using StateMatrix = Eigen::Matrix<double, ErrorState::kSize, ErrorState::kSize>;

/// A linear Kalman filter on the error state: covariance propagation with a given transition
/// and process noise, and 3-dimensional updates in Joseph form with a chi-square gate. The
/// error estimate is accumulated until the owner feeds it back and calls clear_estimate().
class ErrorStateFilter {
 public:
  using Matrix3x15 = Eigen::Matrix<double, 3, ErrorState::kSize>;

  void reset(const StateMatrix& P0) noexcept;
  /// P <- Phi P Phi^T + Qd, x <- Phi x; symmetrised.
  void propagate(const StateMatrix& Phi, const StateMatrix& Qd) noexcept;
  /// Update with residual z = H x + noise(R). Returns false (and changes nothing) when the
  /// normalised innovation squared exceeds `gate` (0 = no gate) or S is not positive.
  bool update(const Eigen::Vector3d& z, const Matrix3x15& H, const Eigen::Matrix3d& R,
              double gate) noexcept;
  /// Scalar update: residual z = h x + noise(r), same gate rule (1 degree of freedom).
  bool update(double z, const Eigen::Matrix<double, 1, ErrorState::kSize>& h, double r,
              double gate) noexcept;
  [[nodiscard]] const StateVector& estimate() const noexcept { return x_; }
  [[nodiscard]] const StateMatrix& covariance() const noexcept { return p_; }
  StateMatrix& covariance() noexcept { return p_; }
  void clear_estimate() noexcept { x_.setZero(); }
  /// Normalised innovation squared of the last update attempt.
  [[nodiscard]] double last_nis() const noexcept { return last_nis_; }

 private:
  StateVector x_ = StateVector::Zero();
  StateMatrix p_ = StateMatrix::Identity();
  double last_nis_ = 0.0;
};

}  // namespace gyrocompass::estimator
