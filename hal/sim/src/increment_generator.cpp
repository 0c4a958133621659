#include "gyrocompass/hal/sim/increment_generator.hpp"

#include <Eigen/Geometry>
#include <GeographicLib/Constants.hpp>
#include <GeographicLib/NormalGravity.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "gyrocompass/common/units.hpp"
#include "gyrocompass/hal/sim/local_earth.hpp"
#include "gyrocompass/hal/sim/sim_config.hpp"
#include "gyrocompass/hal/source_error.hpp"
#include "gyrocompass/hal/standard_gravity.hpp"

namespace gyrocompass::hal::sim {
namespace {

using common::kRadPerDeg;
constexpr double kSecondsPerHour = 3600.0;
constexpr double kSqrtSecondsPerHour = 60.0;
constexpr double kG0PerMilliG = 1e-3 * kStandardGravity_m_s2;
constexpr double kMaxSubstep_s = 1e-3;

void check(const char* field, double value, const NumberRange& range) {
  if (!range.contains(value)) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    throw SourceError("invalid simulator setting " + std::string(field) + " = " + text +
                      ": expected " + to_string(range));
  }
}

}  // namespace

IncrementGenerator::IncrementGenerator(const Trajectory& trajectory, double lat_deg,
                                       double height_m, double rate_hz, const ImuErrorModel& errors)
    : model_(trajectory),
      lat_deg_(lat_deg),
      height_m_(height_m),
      travels_(model_.trajectory().travels()),
      rate_hz_(rate_hz) {
  check("lat_deg", lat_deg, kLatitudeRange);
  check("height_m", height_m, kHeightRange);
  check("rate_hz", rate_hz, kIncrementRateRange);
  check("arw_deg_sqrt_h", errors.arw_deg_sqrt_h, kArwRange);
  check("accel_noise_mg_sqrt_hz", errors.accel_noise_mg_sqrt_hz, kAccelNoiseRange);
  for (const double b : errors.gyro_bias_deg_h) check("gyro_bias_deg_h", b, kGyroBiasRange);
  for (const double b : errors.accel_bias_mg) check("accel_bias_mg", b, kAccelBiasRange);
  check("gyro_quantum_rad", errors.gyro_quantum_rad, kGyroQuantumRange);
  check("accel_quantum_m_s", errors.accel_quantum_m_s, kAccelQuantumRange);
  check("gyro_rrw_deg_h_sqrt_h", errors.gyro_rrw_deg_h_sqrt_h, kGyroRrwRange);
  check("gyro_bias_instability_deg_h", errors.gyro_bias_instability_deg_h,
        kGyroBiasInstabilityRange);
  check("accel_bias_instability_mg", errors.accel_bias_instability_mg, kAccelBiasInstabilityRange);
  check("bias_correlation_time_s", errors.bias_correlation_time_s, kCorrelationTimeRange);

  dt_s_ = 1.0 / rate_hz_;
  substeps_ = static_cast<int>(std::ceil(dt_s_ / kMaxSubstep_s - 1e-9));
  if (substeps_ < 1) substeps_ = 1;

  const double lat_rad = lat_deg * kRadPerDeg;
  omega_ie_n_ = GeographicLib::Constants::WGS84_omega<double>() *
                Eigen::Vector3d(std::cos(lat_rad), 0.0, -std::sin(lat_rad));
  double gamma_north = 0.0;
  double gamma_up = 0.0;
  (void)GeographicLib::NormalGravity::WGS84().Gravity(lat_deg, height_m, gamma_north, gamma_up);
  g_n_ = Eigen::Vector3d(gamma_north, 0.0, -gamma_up);

  for (int axis = 0; axis < 3; ++axis) {
    const auto i = static_cast<std::size_t>(axis);
    gyro_bias_rad_[axis] = errors.gyro_bias_deg_h[i] * kRadPerDeg / kSecondsPerHour * dt_s_;
    accel_bias_m_s_[axis] = errors.accel_bias_mg[i] * kG0PerMilliG * dt_s_;
  }
  const double sqrt_dt = std::sqrt(dt_s_);
  gyro_sigma_rad_ = errors.arw_deg_sqrt_h * kRadPerDeg / kSqrtSecondsPerHour * sqrt_dt;
  accel_sigma_m_s_ = errors.accel_noise_mg_sqrt_hz * kG0PerMilliG * sqrt_dt;
  gyro_quantum_rad_ = errors.gyro_quantum_rad;
  accel_quantum_m_s_ = errors.accel_quantum_m_s;

  static_ = model_.trajectory().is_static();
  if (static_) {
    Eigen::Vector3d w;
    Eigen::Vector3d f;
    body_rates(0.0, w, f);
    static_dtheta_rad_ = w * dt_s_;
    static_dv_m_s_ = f * dt_s_;
  }
  rng_.seed(errors.seed);

  // Coloured noise. Rate random walk K [rad/s/sqrt(s)]: the bias steps by K sqrt(dt) per sample.
  constexpr double kRadPerSecondPerDegPerHour = kRadPerDeg / kSecondsPerHour;
  rrw_step_rad_s_ =
      errors.gyro_rrw_deg_h_sqrt_h * kRadPerSecondPerDegPerHour / kSqrtSecondsPerHour * sqrt_dt;
  // Gauss-Markov b' = -b / tau + w: exact discretisation b <- a b + sigma sqrt(1 - a^2) n.
  gm_decay_ = std::exp(-dt_s_ / errors.bias_correlation_time_s);
  const double gm_innovation = std::sqrt(1.0 - gm_decay_ * gm_decay_);
  const double gyro_gm_sigma = errors.gyro_bias_instability_deg_h * kRadPerSecondPerDegPerHour;
  const double accel_gm_sigma = errors.accel_bias_instability_mg * kG0PerMilliG;
  gyro_gm_step_rad_s_ = gyro_gm_sigma * gm_innovation;
  accel_gm_step_m_s2_ = accel_gm_sigma * gm_innovation;
  for (int axis = 0; axis < 3 && gyro_gm_sigma > 0.0; ++axis)
    gyro_gm_bias_rad_s_[axis] = gyro_gm_sigma * normal_(rng_);
  for (int axis = 0; axis < 3 && accel_gm_sigma > 0.0; ++axis)
    accel_gm_bias_m_s2_[axis] = accel_gm_sigma * normal_(rng_);
}

void IncrementGenerator::body_rates(double t_s, Eigen::Vector3d& omega_ib_b_rad_s,
                                    Eigen::Vector3d& f_b_m_s2) const noexcept {
  const TrajectoryModel::State s = model_.at(t_s);
  if (travels_) {
    const LocalEarth earth = local_earth_at(lat_deg_, height_m_, s.position_n_m);
    const Eigen::Vector3d omega_en_n = earth.transport_rate_n_rad_s(s.velocity_n_m_s);
    const Eigen::Vector3d& omega_ie_n = earth.omega_ie_n_rad_s;
    omega_ib_b_rad_s = s.omega_nb_b_rad_s + s.R_nb.transpose() * (omega_ie_n + omega_en_n);
    f_b_m_s2 = s.R_nb.transpose() * (s.accel_n_m_s2 - earth.g_n_m_s2 +
                                     (2.0 * omega_ie_n + omega_en_n).cross(s.velocity_n_m_s));
    return;
  }
  omega_ib_b_rad_s = s.omega_nb_b_rad_s + s.R_nb.transpose() * omega_ie_n_;
  f_b_m_s2 =
      s.R_nb.transpose() * (s.accel_n_m_s2 - g_n_ + 2.0 * omega_ie_n_.cross(s.velocity_n_m_s));
}

ImuIncrement IncrementGenerator::exact(std::uint64_t index) const noexcept {
  ImuIncrement inc;
  inc.t_s = static_cast<double>(index + 1) * dt_s_;
  if (static_) {
    inc.dtheta_rad = static_dtheta_rad_;
    inc.dv_m_s = static_dv_m_s_;
    return inc;
  }
  // 3-point Gauss-Legendre on [-1, 1]: nodes 0, +-sqrt(3/5), weights 8/9, 5/9.
  static const double kNode = std::sqrt(0.6);
  constexpr double kWeights[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  const double nodes[3] = {-kNode, 0.0, kNode};
  const double t0 = static_cast<double>(index) * dt_s_;
  const double h = dt_s_ / substeps_;
  Eigen::Vector3d w;
  Eigen::Vector3d f;
  for (int k = 0; k < substeps_; ++k) {
    const double mid = t0 + (k + 0.5) * h;
    for (int n = 0; n < 3; ++n) {
      body_rates(mid + 0.5 * h * nodes[n], w, f);
      const double weight = 0.5 * h * kWeights[n];
      inc.dtheta_rad += weight * w;
      inc.dv_m_s += weight * f;
    }
  }
  return inc;
}

ImuIncrement IncrementGenerator::next_error_free() noexcept { return exact(count_++); }

ImuIncrement IncrementGenerator::next() noexcept {
  ImuIncrement inc = exact(count_++);
  inc.dtheta_rad += gyro_bias_rad_;
  inc.dv_m_s += accel_bias_m_s_;
  if (gyro_sigma_rad_ > 0.0) {
    for (int axis = 0; axis < 3; ++axis) inc.dtheta_rad[axis] += gyro_sigma_rad_ * normal_(rng_);
  }
  if (accel_sigma_m_s_ > 0.0) {
    for (int axis = 0; axis < 3; ++axis) inc.dv_m_s[axis] += accel_sigma_m_s_ * normal_(rng_);
  }
  // Coloured noise: the bias over this interval is taken at its start (the walk steps after).
  if (rrw_step_rad_s_ > 0.0) {
    inc.dtheta_rad += rrw_bias_rad_s_ * dt_s_;
    for (int axis = 0; axis < 3; ++axis) rrw_bias_rad_s_[axis] += rrw_step_rad_s_ * normal_(rng_);
  }
  if (gyro_gm_step_rad_s_ > 0.0) {
    inc.dtheta_rad += gyro_gm_bias_rad_s_ * dt_s_;
    for (int axis = 0; axis < 3; ++axis) {
      gyro_gm_bias_rad_s_[axis] =
          gm_decay_ * gyro_gm_bias_rad_s_[axis] + gyro_gm_step_rad_s_ * normal_(rng_);
    }
  }
  if (accel_gm_step_m_s2_ > 0.0) {
    inc.dv_m_s += accel_gm_bias_m_s2_ * dt_s_;
    for (int axis = 0; axis < 3; ++axis) {
      accel_gm_bias_m_s2_[axis] =
          gm_decay_ * accel_gm_bias_m_s2_[axis] + accel_gm_step_m_s2_ * normal_(rng_);
    }
  }
  // Quantise the running sums; an output is the difference of consecutive quantised sums.
  const auto quantise = [this](std::size_t channel, double& value, double quantum) {
    if (!(quantum > 0.0)) return;
    sum_[channel] += value;
    const auto counts = static_cast<std::int64_t>(std::llround(sum_[channel] / quantum));
    value = static_cast<double>(counts - counts_[channel]) * quantum;
    counts_[channel] = counts;
  };
  for (int axis = 0; axis < 3; ++axis) {
    const auto i = static_cast<std::size_t>(axis);
    quantise(i, inc.dtheta_rad[axis], gyro_quantum_rad_);
    quantise(i + 3, inc.dv_m_s[axis], accel_quantum_m_s_);
  }
  return inc;
}

}  // namespace gyrocompass::hal::sim
