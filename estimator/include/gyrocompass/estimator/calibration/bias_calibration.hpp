#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "gyrocompass/estimator/calibration/static_pose.hpp"
#include "gyrocompass/estimator/earth_model.hpp"
#include "gyrocompass/estimator/noise_model.hpp"

namespace gyrocompass::estimator {

/// Which constraints determine the gyro bias.
enum class CalibrationMethod : std::uint8_t {
  /// Per pose, the magnitude |w_i - b_w| = Omega_e and the component along the measured
  /// vertical (w_i - b_w) . u_i = Omega_e sin(lat), u_i = (a_i - b_a) / |a_i - b_a| (the specific
  /// force of a still IMU points up). Both together fix the earth rate's north and up
  /// components in each pose; only east (the heading) stays free.
  kJoint = 0,
  /// The paper's Eq. 6-7: magnitudes only (one constraint per pose for each sensor).
  kPaper = 1,
};
[[nodiscard]] const char* to_string(CalibrationMethod method) noexcept;  ///< "joint", "paper"

/// Accelerometer error model.
enum class AccelModel : std::uint8_t {
  kBias = 0,  ///< a_true = a - b_a (3 parameters)
  /// a_true = M (a - b_a), M upper triangular: scale factors on the diagonal, misalignment
  /// (non-orthogonality) above it; 9 parameters. Upper triangular fixes the rotation about
  /// which magnitudes say nothing (the accelerometer frame is the body frame's reference).
  kScaleMisalignment = 1,
};
[[nodiscard]] const char* to_string(AccelModel model) noexcept;  ///< "bias", "scale_misalignment"

/// Options of calibrate_biases().
struct CalibrationOptions {
  CalibrationMethod method = CalibrationMethod::kJoint;
  AccelModel accel_model = AccelModel::kBias;
  /// Fewest poses accepted; 0 = automatic: accelerometer parameters + 3 (6 for kBias, 12 for
  /// kScaleMisalignment, as Tedaldi et al. recommend), so that the residuals can show a bad fit.
  /// Explicit values must exceed the accelerometer parameter count.
  std::size_t min_poses = 0;
  /// Refuse when the condition number of the weighted Jacobian of either fit (in parameters
  /// scaled to the averaging noise, so that its columns are commensurate) exceeds this: the
  /// poses are too similar to separate the biases. [10, 1e8]
  double max_condition = 100.0;
  /// Huber threshold on standardised residuals (IRLS weights min(1, k s / |z|), s the robust
  /// residual scale); 0 = plain least squares. [0, 10]
  double huber_k = 1.5;
  /// Densities used to weight the poses when the poses carry no noise estimate (noise_dof = 0).
  NoiseModel noise = NoiseModel::kvh1750();
};

/// Per-pose residuals at the solution, in the sensor's units.
struct PoseResidual {
  double accel_magnitude_m_s2 = 0.0;  ///< |M (a_i - b_a)| - g
  double gyro_magnitude_rad_s = 0.0;  ///< |w_i - b_w| - Omega_e
  /// (w_i - b_w) . u_i - Omega_e sin(lat) (plumb line); also reported for kPaper (not fitted).
  double gyro_vertical_rad_s = 0.0;
  double accel_weight = 1.0;  ///< final robust (Huber) weight, (0, 1]
  double gyro_weight = 1.0;   ///< smaller of the two gyro residuals' weights
};

/// Result of calibrate_biases(). `ok` false: `reason` says why (too few poses, unobservable,
/// solver failure) and the numbers are not meaningful beyond the diagnostics filled so far.
struct CalibrationResult {
  bool ok = false;
  std::string reason;
  CalibrationMethod method = CalibrationMethod::kJoint;
  AccelModel accel_model = AccelModel::kBias;
  std::size_t poses = 0;         ///< poses used
  std::size_t poses_needed = 0;  ///< the minimum applied

  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();      ///< b_w, body [rad/s]
  Eigen::Vector3d gyro_bias_std_rad_s = Eigen::Vector3d::Zero();  ///< 1-sigma [rad/s]
  Eigen::Matrix3d gyro_bias_cov_rad2_s2 = Eigen::Matrix3d::Zero();
  Eigen::Vector3d accel_bias_m_s2 = Eigen::Vector3d::Zero();      ///< b_a, body [m/s^2]
  Eigen::Vector3d accel_bias_std_m_s2 = Eigen::Vector3d::Zero();  ///< 1-sigma [m/s^2]
  Eigen::Matrix3d accel_bias_cov_m2_s4 = Eigen::Matrix3d::Zero();
  /// M of the accelerometer model (identity for kBias): corrected = M (raw - b_a).
  Eigen::Matrix3d accel_matrix = Eigen::Matrix3d::Identity();
  /// 1-sigma of M's free entries (zero elsewhere and for kBias).
  Eigen::Matrix3d accel_matrix_std = Eigen::Matrix3d::Zero();

  double accel_residual_rms_m_s2 = 0.0;  ///< RMS of accel_magnitude_m_s2 over the poses
  double gyro_residual_rms_rad_s = 0.0;  ///< RMS of the fitted gyro residuals
  /// Reduced chi-square of each fit (1 = residuals as small as the noise predicts); the
  /// covariance is scaled by max(1, it), so unmodelled errors widen the sigmas.
  double accel_chi2_dof = 0.0;
  double gyro_chi2_dof = 0.0;
  double accel_condition = 0.0;  ///< condition number of the accelerometer fit's Jacobian
  double gyro_condition = 0.0;   ///< condition number of the gyro fit's Jacobian
  int accel_iterations = 0;      ///< IRLS rounds (each a Levenberg-Marquardt solve)
  int gyro_iterations = 0;
  /// Densities that weighted the poses: pooled from the poses' own noise estimates, else the
  /// options' noise model. Gyro [rad/sqrt(s)], accelerometer [m/s/sqrt(s)].
  double gyro_density_rad_sqrt_s = 0.0;
  double accel_density_m_s_sqrt_s = 0.0;
  bool noise_measured = false;          ///< the densities came from the data
  std::vector<PoseResidual> residuals;  ///< one per pose, in the order given
};

/// Multi-position bias calibration of a static IMU (paper section II, Eq. 6-7, extended).
///
/// Accelerometer: argmin sum_i w_i z_i^2, z_i = (|M (a_i - b_a)| - g) / sigma_a,i, with g the
/// normal gravity of `earth` (GeographicLib) and sigma_a,i = density_a / sqrt(T_i).
/// Gyro (kJoint): per pose the magnitude residual r1 = |w_i - b_w| - Omega_e and the vertical
/// residual r2 = (w_i - b_w) . u_i - Omega_e sin(lat) (exactly: the earth rate's component along
/// the normal-gravity plumb line, which above the ellipsoid tilts by ~1e-7 rad). Both are
/// projections of the same noise (sigma_w,i = density_w / sqrt(T_i) per axis) on directions at the
/// angle between the earth axis and the vertical, so they are correlated with rho = sin(lat); they
/// are whitened: z1 = r1 / sigma, z2 = (r2 - rho r1) / (sigma sqrt(1 - rho^2)). Above |lat| = 87
/// deg, where the vertical adds nothing, kJoint falls back to magnitudes. Gyro (kPaper): z = r1 /
/// sigma only (Eq. 7).
///
/// Each fit is a Levenberg-Marquardt solve (Eigen unsupported NonLinearOptimization, MINPACK
/// lmder with analytic Jacobians) from zero biases (M = I), inside an IRLS loop for the Huber
/// loss: weights w = min(1, k s / |z|), s = max(1, 1.4826 median |z|), until the weights settle.
/// Covariance: (J^T W J)^-1 max(1, chi2 / dof), J the Jacobian of z at the solution.
///
/// Refuses (ok = false, reason) with fewer poses than needed, a non-positive pose duration, a
/// condition number above max_condition (naming the weakest body direction), or a solver
/// failure. Never throws for data; throws std::invalid_argument for options out of range.
[[nodiscard]] CalibrationResult calibrate_biases(std::span<const StaticPose> poses,
                                                 const EarthModel& earth,
                                                 const CalibrationOptions& options = {});

}  // namespace gyrocompass::estimator
