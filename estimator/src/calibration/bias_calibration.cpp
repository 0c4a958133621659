#include "gyrocompass/estimator/calibration/bias_calibration.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <unsupported/Eigen/NonLinearOptimization>

#include "gyrocompass/common/range.hpp"
#include "gyrocompass/common/text.hpp"

namespace gyrocompass::estimator {
namespace {

constexpr double kMadToSigma = 1.4826;  // sigma of a Gaussian = 1.4826 * its median |z|
constexpr int kMaxIrlsRounds = 20;
constexpr double kWeightTolerance = 1e-4;
// Above this |latitude| the vertical earth-rate constraint adds almost nothing new (its part
// orthogonal to the magnitude constraint is cos(lat)) and its whitening divides by ~0.
constexpr double kJointMaxLatitudeDeg = 87.0;
constexpr std::size_t kBiasParameters = 3;
constexpr std::size_t kFullParameters = 9;

using common::format;

double median_abs(const Eigen::VectorXd& z) {
  std::vector<double> values(static_cast<std::size_t>(z.size()));
  for (Eigen::Index i = 0; i < z.size(); ++i) values[static_cast<std::size_t>(i)] = std::abs(z[i]);
  if (values.empty()) return 0.0;
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

/// A least-squares problem in scaled parameters x (p = p0 + D x): standardised residuals z(x)
/// and their Jacobian. The functor interface below is what Eigen's LevenbergMarquardt calls;
/// it minimises sum (sqrt(w_i) z_i)^2.
class Problem {
 public:
  virtual ~Problem() = default;
  Problem() = default;
  Problem(const Problem&) = delete;
  Problem& operator=(const Problem&) = delete;
  [[nodiscard]] virtual int inputs() const = 0;
  [[nodiscard]] virtual int values() const = 0;
  virtual void residuals(const Eigen::VectorXd& x, Eigen::VectorXd& z) const = 0;
  virtual void jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& J) const = 0;
  /// Physical parameter name of x[j], for messages.
  [[nodiscard]] virtual std::string name(int j) const = 0;
  Eigen::VectorXd sqrt_w;
};

/// Adapter with the interface Eigen::LevenbergMarquardt expects.
struct WeightedFunctor {
  using Scalar = double;
  const Problem* problem = nullptr;
  [[nodiscard]] int inputs() const { return problem->inputs(); }
  [[nodiscard]] int values() const { return problem->values(); }
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& fvec) const {
    problem->residuals(x, fvec);
    fvec.array() *= problem->sqrt_w.array();
    return 0;
  }
  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& fjac) const {
    problem->jacobian(x, fjac);
    fjac = problem->sqrt_w.asDiagonal() * fjac;
    return 0;
  }
};

/// Accelerometer magnitudes: z_i = (|M (a_i - b)| - g) / sigma_i.
class AccelProblem final : public Problem {
 public:
  AccelProblem(const std::vector<Eigen::Vector3d>& a, const std::vector<double>& sigma, double g,
               bool full, double bias_scale)
      : a_(a),
        sigma_(sigma),
        g_(g),
        full_(full),
        bias_scale_(bias_scale),
        matrix_scale_(bias_scale / g) {
    sqrt_w = Eigen::VectorXd::Ones(values());
  }
  [[nodiscard]] int inputs() const override {
    return static_cast<int>(full_ ? kFullParameters : kBiasParameters);
  }
  [[nodiscard]] int values() const override { return static_cast<int>(a_.size()); }

  [[nodiscard]] Eigen::Vector3d bias(const Eigen::VectorXd& x) const {
    return bias_scale_ * x.head<3>();
  }
  [[nodiscard]] Eigen::Matrix3d matrix(const Eigen::VectorXd& x) const {
    Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
    if (full_) {
      M(0, 0) += matrix_scale_ * x[3];
      M(1, 1) += matrix_scale_ * x[4];
      M(2, 2) += matrix_scale_ * x[5];
      M(0, 1) = matrix_scale_ * x[6];
      M(0, 2) = matrix_scale_ * x[7];
      M(1, 2) = matrix_scale_ * x[8];
    }
    return M;
  }
  /// Parameter scale D_j (p_j = p0_j + D_j x_j).
  [[nodiscard]] double scale(int j) const { return j < 3 ? bias_scale_ : matrix_scale_; }

  void residuals(const Eigen::VectorXd& x, Eigen::VectorXd& z) const override {
    const Eigen::Vector3d b = bias(x);
    const Eigen::Matrix3d M = matrix(x);
    z.resize(values());
    for (std::size_t i = 0; i < a_.size(); ++i) {
      z[static_cast<Eigen::Index>(i)] = ((M * (a_[i] - b)).norm() - g_) / sigma_[i];
    }
  }
  void jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& J) const override {
    const Eigen::Vector3d b = bias(x);
    const Eigen::Matrix3d M = matrix(x);
    J.resize(values(), inputs());
    for (std::size_t i = 0; i < a_.size(); ++i) {
      const auto row = static_cast<Eigen::Index>(i);
      const Eigen::Vector3d v = a_[i] - b;
      const Eigen::Vector3d y = M * v;
      const Eigen::Vector3d n = y / y.norm();
      const double inv = 1.0 / sigma_[i];
      J.block<1, 3>(row, 0) = -(M.transpose() * n).transpose() * bias_scale_ * inv;
      if (full_) {
        const double s = matrix_scale_ * inv;
        J(row, 3) = n[0] * v[0] * s;
        J(row, 4) = n[1] * v[1] * s;
        J(row, 5) = n[2] * v[2] * s;
        J(row, 6) = n[0] * v[1] * s;
        J(row, 7) = n[0] * v[2] * s;
        J(row, 8) = n[1] * v[2] * s;
      }
    }
  }
  [[nodiscard]] std::string name(int j) const override {
    static const char* const kNames[] = {"bias x",          "bias y",          "bias z",
                                         "scale x",         "scale y",         "scale z",
                                         "misalignment xy", "misalignment xz", "misalignment yz"};
    return std::string("accelerometer ") + kNames[j];
  }

 private:
  const std::vector<Eigen::Vector3d>& a_;
  const std::vector<double>& sigma_;
  double g_;
  bool full_;
  double bias_scale_;
  double matrix_scale_;
};

/// Gyro: magnitudes, and for the joint method the whitened vertical components.
class GyroProblem final : public Problem {
 public:
  GyroProblem(const std::vector<Eigen::Vector3d>& w, const std::vector<Eigen::Vector3d>& up,
              const std::vector<double>& sigma, double omega, double sin_lat, bool joint,
              double bias_scale)
      : w_(w),
        up_(up),
        sigma_(sigma),
        omega_(omega),
        sin_lat_(sin_lat),
        cos_lat_(std::sqrt(std::max(0.0, 1.0 - sin_lat * sin_lat))),
        joint_(joint),
        bias_scale_(bias_scale) {
    sqrt_w = Eigen::VectorXd::Ones(values());
  }
  [[nodiscard]] int inputs() const override { return 3; }
  [[nodiscard]] int values() const override {
    return static_cast<int>(w_.size() * (joint_ ? 2 : 1));
  }
  [[nodiscard]] Eigen::Vector3d bias(const Eigen::VectorXd& x) const { return bias_scale_ * x; }

  /// Unwhitened residuals of pose i [rad/s]: magnitude and vertical.
  void raw(std::size_t i, const Eigen::Vector3d& b, double& r1, double& r2) const {
    const Eigen::Vector3d v = w_[i] - b;
    r1 = v.norm() - omega_;
    r2 = v.dot(up_[i]) - omega_ * sin_lat_;
  }
  void residuals(const Eigen::VectorXd& x, Eigen::VectorXd& z) const override {
    const Eigen::Vector3d b = bias(x);
    z.resize(values());
    const auto n = static_cast<Eigen::Index>(w_.size());
    for (std::size_t i = 0; i < w_.size(); ++i) {
      const auto row = static_cast<Eigen::Index>(i);
      double r1 = 0.0;
      double r2 = 0.0;
      raw(i, b, r1, r2);
      z[row] = r1 / sigma_[i];
      if (joint_) z[n + row] = (r2 - sin_lat_ * r1) / (sigma_[i] * cos_lat_);
    }
  }
  void jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& J) const override {
    const Eigen::Vector3d b = bias(x);
    J.resize(values(), 3);
    const auto n = static_cast<Eigen::Index>(w_.size());
    for (std::size_t i = 0; i < w_.size(); ++i) {
      const auto row = static_cast<Eigen::Index>(i);
      const Eigen::Vector3d v = w_[i] - b;
      const Eigen::Vector3d d1 = -v / v.norm();  // d r1 / d b
      const Eigen::Vector3d d2 = -up_[i];        // d r2 / d b
      J.row(row) = d1.transpose() * (bias_scale_ / sigma_[i]);
      if (joint_) {
        J.row(n + row) = (d2 - sin_lat_ * d1).transpose() * (bias_scale_ / (sigma_[i] * cos_lat_));
      }
    }
  }
  [[nodiscard]] std::string name(int j) const override {
    static const char* const kNames[] = {"gyro bias x", "gyro bias y", "gyro bias z"};
    return kNames[j];
  }

 private:
  const std::vector<Eigen::Vector3d>& w_;
  const std::vector<Eigen::Vector3d>& up_;
  const std::vector<double>& sigma_;
  double omega_;
  double sin_lat_;
  double cos_lat_;
  bool joint_;
  double bias_scale_;
};

/// Condition number of J (largest over smallest singular value) and the weakest direction
/// (right singular vector of the smallest one). J is taken in the scaled parameters, whose units
/// make its columns commensurate (a bias column holds unit vectors over sigma ratios of order
/// one); normalising the columns instead would hide a geometric degeneracy (a bias axis that
/// the poses barely excite has a tiny column, not a badly scaled one). Infinity when singular.
double condition_number(const Eigen::MatrixXd& J, Eigen::VectorXd* weakest) {
  if (!J.allFinite()) return std::numeric_limits<double>::infinity();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  if (weakest) *weakest = svd.matrixV().col(s.size() - 1);
  const double smallest = s[s.size() - 1];
  return smallest > 0.0 ? s[0] / smallest : std::numeric_limits<double>::infinity();
}

std::string describe_direction(const Problem& problem, const Eigen::VectorXd& v) {
  if (v.size() == 3 || problem.inputs() == 3) {
    const Eigen::Vector3d d = v.head<3>().normalized();
    return format("body direction (%.2f, %.2f, %.2f)", d[0], d[1], d[2]);
  }
  Eigen::Index worst = 0;
  v.cwiseAbs().maxCoeff(&worst);
  return "mostly " + problem.name(static_cast<int>(worst));
}

struct FitOutcome {
  bool ok = false;
  std::string reason;
  Eigen::VectorXd x;
  Eigen::VectorXd z;        // standardised residuals at x
  Eigen::VectorXd weights;  // final IRLS weights
  Eigen::MatrixXd cov_x;    // covariance of x
  double chi2_dof = 0.0;
  double condition = 0.0;
  int rounds = 0;
};

FitOutcome fit(Problem& problem, const char* sensor, std::size_t poses,
               const CalibrationOptions& options, const char* hint) {
  FitOutcome out;
  const int n = problem.inputs();
  const int m = problem.values();
  out.x = Eigen::VectorXd::Zero(n);
  out.weights = Eigen::VectorXd::Ones(m);

  // Observability first, at the starting point: a rank-deficient geometry cannot be fixed by
  // iterating.
  Eigen::MatrixXd J;
  problem.jacobian(out.x, J);
  Eigen::VectorXd weakest;
  out.condition = condition_number(J, &weakest);
  if (!(out.condition <= options.max_condition)) {
    out.reason = format(
        "the %s calibration is not observable from these %zu poses: condition number %.3g "
        "exceeds %.3g (weakest: %s); %s",
        sensor, poses, out.condition, options.max_condition,
        describe_direction(problem, weakest).c_str(), hint);
    return out;
  }

  WeightedFunctor functor{&problem};
  for (int round = 1; round <= kMaxIrlsRounds; ++round) {
    out.rounds = round;
    problem.sqrt_w = out.weights.cwiseSqrt();
    Eigen::LevenbergMarquardt<WeightedFunctor> lm(functor);
    const auto status = lm.minimize(out.x);
    if (status == Eigen::LevenbergMarquardtSpace::ImproperInputParameters ||
        status == Eigen::LevenbergMarquardtSpace::TooManyFunctionEvaluation || !out.x.allFinite()) {
      out.reason = format("the %s fit did not converge (Levenberg-Marquardt status %d)", sensor,
                          static_cast<int>(status));
      return out;
    }
    problem.residuals(out.x, out.z);
    if (!(options.huber_k > 0.0)) break;
    const double scale = std::max(1.0, kMadToSigma * median_abs(out.z));
    const double threshold = options.huber_k * scale;
    Eigen::VectorXd next(m);
    for (int i = 0; i < m; ++i) {
      const double a = std::abs(out.z[i]);
      next[i] = a <= threshold ? 1.0 : threshold / a;
    }
    const double change = (next - out.weights).cwiseAbs().maxCoeff();
    out.weights = next;
    if (change < kWeightTolerance) break;
  }
  problem.residuals(out.x, out.z);
  problem.jacobian(out.x, J);
  const Eigen::MatrixXd Jw = out.weights.cwiseSqrt().asDiagonal() * J;
  out.condition = condition_number(Jw, &weakest);
  if (!(out.condition <= options.max_condition)) {
    out.reason = format(
        "the %s calibration is not observable from these %zu poses at the solution: condition "
        "number %.3g exceeds %.3g (weakest: %s); %s",
        sensor, poses, out.condition, options.max_condition,
        describe_direction(problem, weakest).c_str(), hint);
    return out;
  }
  const double chi2 = out.weights.dot(out.z.cwiseAbs2());
  const int dof = m - n;
  out.chi2_dof = dof > 0 ? chi2 / dof : 0.0;
  const Eigen::MatrixXd H = Jw.transpose() * Jw;
  out.cov_x = H.ldlt().solve(Eigen::MatrixXd::Identity(n, n)) * std::max(1.0, out.chi2_dof);
  out.ok = out.cov_x.allFinite();
  if (!out.ok) out.reason = format("the %s fit has a singular information matrix", sensor);
  return out;
}

void require_option(bool ok, const char* field, double value, const char* range) {
  common::require_in_range(ok, "CalibrationOptions", field, value, range);
}

}  // namespace

const char* to_string(CalibrationMethod method) noexcept {
  switch (method) {
    case CalibrationMethod::kJoint:
      return "joint";
    case CalibrationMethod::kPaper:
      return "paper";
  }
  return "unknown";
}

const char* to_string(AccelModel model) noexcept {
  switch (model) {
    case AccelModel::kBias:
      return "bias";
    case AccelModel::kScaleMisalignment:
      return "scale_misalignment";
  }
  return "unknown";
}

CalibrationResult calibrate_biases(std::span<const StaticPose> poses, const EarthModel& earth,
                                   const CalibrationOptions& options) {
  const bool full = options.accel_model == AccelModel::kScaleMisalignment;
  const std::size_t accel_params = full ? kFullParameters : kBiasParameters;
  require_option(
      options.min_poses == 0 || options.min_poses > accel_params, "min_poses",
      static_cast<double>(options.min_poses),
      full ? "0 (automatic) or [10, inf) for the 9-parameter model" : "0 (automatic) or [4, inf)");
  require_option(options.max_condition >= 10.0 && options.max_condition <= 1e8, "max_condition",
                 options.max_condition, "[10, 1e8]");
  require_option(options.huber_k >= 0.0 && options.huber_k <= 10.0, "huber_k", options.huber_k,
                 "[0, 10]");

  CalibrationResult result;
  result.method = options.method;
  result.accel_model = options.accel_model;
  result.poses = poses.size();
  result.poses_needed = options.min_poses != 0 ? options.min_poses : accel_params + 3;
  if (poses.size() < result.poses_needed) {
    result.reason = format(
        "found %zu static poses, need %zu: the %zu-parameter accelerometer model needs at least "
        "%zu magnitudes, and the rest show whether the model fits",
        poses.size(), result.poses_needed, accel_params, accel_params);
    return result;
  }
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (!(poses[i].duration_s > 0.0) || !poses[i].gyro_mean_rad_s.allFinite() ||
        !poses[i].accel_mean_m_s2.allFinite()) {
      result.reason =
          format("pose %zu has no usable mean (duration %.3g s)", i + 1, poses[i].duration_s);
      return result;
    }
  }

  // Densities: pooled from the poses' block-mean scatter (data), else the configured model.
  double gyro_ss = 0.0;
  double accel_ss = 0.0;
  double dof = 0.0;
  for (const StaticPose& p : poses) {
    if (p.noise_dof == 0) continue;
    const double d = static_cast<double>(p.noise_dof);
    gyro_ss += d * p.gyro_density_rad_sqrt_s.squaredNorm() / 3.0;
    accel_ss += d * p.accel_density_m_s_sqrt_s.squaredNorm() / 3.0;
    dof += d;
  }
  result.noise_measured = dof > 0.0 && gyro_ss > 0.0 && accel_ss > 0.0;
  result.gyro_density_rad_sqrt_s =
      result.noise_measured ? std::sqrt(gyro_ss / dof) : options.noise.gyro_arw_rad_sqrt_s;
  result.accel_density_m_s_sqrt_s =
      result.noise_measured ? std::sqrt(accel_ss / dof) : options.noise.accel_vrw_m_s_sqrt_s;
  if (!(result.gyro_density_rad_sqrt_s > 0.0) || !(result.accel_density_m_s_sqrt_s > 0.0)) {
    result.reason =
        "no noise density to weight the poses: the poses carry no noise estimate "
        "and the noise model is zero";
    return result;
  }

  std::vector<Eigen::Vector3d> accel;
  std::vector<Eigen::Vector3d> gyro;
  std::vector<double> accel_sigma;
  std::vector<double> gyro_sigma;
  double mean_duration_s = 0.0;
  for (const StaticPose& p : poses) {
    accel.push_back(p.accel_mean_m_s2);
    gyro.push_back(p.gyro_mean_rad_s);
    const double root_t = std::sqrt(p.duration_s);
    accel_sigma.push_back(result.accel_density_m_s_sqrt_s / root_t);
    gyro_sigma.push_back(result.gyro_density_rad_sqrt_s / root_t);
    mean_duration_s += p.duration_s / static_cast<double>(poses.size());
  }
  const double g = earth.gravity_m_s2();
  const double omega = earth.earth_rate_rad_s();

  // 1. Accelerometer (Eq. 6, optionally with scale and misalignment).
  AccelProblem accel_problem(accel, accel_sigma, g, full,
                             result.accel_density_m_s_sqrt_s / std::sqrt(mean_duration_s));
  const FitOutcome af = fit(accel_problem, "accelerometer", poses.size(), options,
                            "turn the IMU so that gravity falls along clearly different body "
                            "directions (each axis up and down, plus oblique tilts)");
  result.accel_condition = af.condition;
  result.accel_iterations = af.rounds;
  if (!af.ok) {
    result.reason = af.reason;
    return result;
  }
  result.accel_bias_m_s2 = accel_problem.bias(af.x);
  result.accel_matrix = accel_problem.matrix(af.x);
  {
    Eigen::VectorXd D(accel_problem.inputs());
    for (int j = 0; j < D.size(); ++j) D[j] = accel_problem.scale(j);
    const Eigen::MatrixXd cov = D.asDiagonal() * af.cov_x * D.asDiagonal();
    result.accel_bias_cov_m2_s4 = cov.topLeftCorner<3, 3>();
    result.accel_bias_std_m_s2 = cov.diagonal().head<3>().cwiseSqrt();
    if (full) {
      const Eigen::VectorXd s = cov.diagonal().cwiseSqrt();
      result.accel_matrix_std(0, 0) = s[3];
      result.accel_matrix_std(1, 1) = s[4];
      result.accel_matrix_std(2, 2) = s[5];
      result.accel_matrix_std(0, 1) = s[6];
      result.accel_matrix_std(0, 2) = s[7];
      result.accel_matrix_std(1, 2) = s[8];
    }
  }
  result.accel_chi2_dof = af.chi2_dof;

  // 2. Gyro: magnitudes (Eq. 7), plus the vertical earth-rate component for kJoint.
  std::vector<Eigen::Vector3d> up;
  for (const Eigen::Vector3d& a : accel) {
    const Eigen::Vector3d f = result.accel_matrix * (a - result.accel_bias_m_s2);
    up.push_back(f / f.norm());
  }
  // The earth rate's component along the plumb line (up = -g_n / |g_n|): Omega_e sin(lat) on
  // the ellipsoid; above it normal gravity tilts slightly north-south, which this accounts for.
  const double sin_up = earth.omega_ie_n_rad_s().dot(-earth.gravity_n_m_s2().normalized()) / omega;
  const bool joint = options.method == CalibrationMethod::kJoint &&
                     std::abs(earth.latitude_deg()) <= kJointMaxLatitudeDeg;
  GyroProblem gyro_problem(gyro, up, gyro_sigma, omega, sin_up, joint,
                           result.gyro_density_rad_sqrt_s / std::sqrt(mean_duration_s));
  const FitOutcome gf = fit(gyro_problem, "gyro", poses.size(), options,
                            "turn the IMU so that the earth axis falls along clearly different "
                            "body directions (change heading and tilt between poses)");
  result.gyro_condition = gf.condition;
  result.gyro_iterations = gf.rounds;
  if (!gf.ok) {
    result.reason = gf.reason;
    return result;
  }
  result.gyro_bias_rad_s = gyro_problem.bias(gf.x);
  const double gs = result.gyro_density_rad_sqrt_s / std::sqrt(mean_duration_s);
  result.gyro_bias_cov_rad2_s2 = gf.cov_x * (gs * gs);
  result.gyro_bias_std_rad_s = result.gyro_bias_cov_rad2_s2.diagonal().cwiseSqrt();
  result.gyro_chi2_dof = gf.chi2_dof;

  // Per-pose residuals in sensor units.
  double accel_ss_r = 0.0;
  double gyro_ss_r = 0.0;
  const std::size_t n = poses.size();
  for (std::size_t i = 0; i < n; ++i) {
    PoseResidual r;
    const auto row = static_cast<Eigen::Index>(i);
    r.accel_magnitude_m_s2 = af.z[row] * accel_sigma[i];
    r.accel_weight = af.weights[row];
    gyro_problem.raw(i, result.gyro_bias_rad_s, r.gyro_magnitude_rad_s, r.gyro_vertical_rad_s);
    r.gyro_weight = gf.weights[row];
    if (joint)
      r.gyro_weight = std::min(r.gyro_weight, gf.weights[static_cast<Eigen::Index>(n) + row]);
    accel_ss_r += r.accel_magnitude_m_s2 * r.accel_magnitude_m_s2;
    gyro_ss_r += r.gyro_magnitude_rad_s * r.gyro_magnitude_rad_s;
    if (joint) gyro_ss_r += r.gyro_vertical_rad_s * r.gyro_vertical_rad_s;
    result.residuals.push_back(r);
  }
  result.accel_residual_rms_m_s2 = std::sqrt(accel_ss_r / static_cast<double>(n));
  result.gyro_residual_rms_rad_s = std::sqrt(gyro_ss_r / static_cast<double>(joint ? 2 * n : n));
  result.ok = true;
  return result;
}

}  // namespace gyrocompass::estimator
