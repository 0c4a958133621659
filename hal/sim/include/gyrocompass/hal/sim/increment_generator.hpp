#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <random>

#include "gyrocompass/common/units.hpp"
#include "gyrocompass/hal/option_values.hpp"
#include "gyrocompass/hal/sim/trajectory_model.hpp"

namespace gyrocompass::hal::sim {

inline constexpr NumberRange kGyroQuantumRange{0.0, 0.01, false, false, "rad"};
inline constexpr NumberRange kAccelQuantumRange{0.0, 1.0, false, false, "m/s"};
inline constexpr NumberRange kIncrementRateRange{0.0, common::kMaxImuRate_hz, true, false, "Hz"};

/// Sensor errors added to the exact increments.
struct ImuErrorModel {
  double arw_deg_sqrt_h = 0.012;            ///< gyro angle random walk [deg/sqrt(h)], [0, 10]
  double accel_noise_mg_sqrt_hz = 0.12;     ///< accel white-noise density [mg/sqrt(Hz)], [0, 100]
  std::array<double, 3> gyro_bias_deg_h{};  ///< constant, body X/Y/Z [deg/h]
  std::array<double, 3> accel_bias_mg{};    ///< constant, body X/Y/Z [mg] (1 mg = 1e-3 g0)
  double gyro_quantum_rad = 0.0;   ///< delta-angle count [rad], [0, 0.01]; 0 = not quantised
  double accel_quantum_m_s = 0.0;  ///< delta-velocity count [m/s], [0, 1]; 0 = not quantised
  std::uint64_t seed = 1;          ///< std::mt19937_64 seed
  /// Coloured noise (0 = none), per axis, independent. Gyro rate random walk K: the bias
  /// wanders as K times a Wiener process (Allan deviation K sqrt(tau / 3) at long tau).
  double gyro_rrw_deg_h_sqrt_h = 0.0;  ///< [deg/h/sqrt(h)], [0, 100]
  /// Bias instability as first-order Gauss-Markov processes: steady-state sigma and
  /// correlation time (the Allan deviation peaks near 0.44 sigma at tau of about 1.9 times it).
  double gyro_bias_instability_deg_h = 0.0;  ///< [deg/h], [0, 100]
  double accel_bias_instability_mg = 0.0;    ///< [mg], [0, 100]
  double bias_correlation_time_s = 300.0;    ///< both instabilities [s], [1, 1e6]
};

/// One IMU output interval [t_s - 1/rate, t_s].
struct ImuIncrement {
  double t_s = 0.0;                                      ///< end of the interval [s]
  Eigen::Vector3d dtheta_rad = Eigen::Vector3d::Zero();  ///< integral of omega_ib_b [rad]
  Eigen::Vector3d dv_m_s = Eigen::Vector3d::Zero();      ///< integral of f_b [m/s]
};

/// Inverse strapdown of a Trajectory at a fixed latitude and height on the WGS84 earth:
///   omega_ib_b = omega_nb_b + R_nb^T omega_ie_n,
///   f_b        = R_nb^T (a_n - g_n + 2 omega_ie_n x v_n),
/// g_n = normal gravity (GeographicLib, includes the centrifugal term), a_n and v_n of the IMU
/// point w.r.t. the local-level frame. Without travel (Trajectory::travels() false) the
/// transport rate (v / R, below 1e-7 rad/s for the small oscillatory translations) and the
/// frame's motion with the translation are neglected, the earth terms are those of the origin.
/// With travel the local-level frame moves with the IMU over the ellipsoid:
///   omega_ib_b = omega_nb_b + R_nb^T (omega_ie_n + omega_en_n),
///   f_b        = R_nb^T (a_n + (2 omega_ie_n + omega_en_n) x v_n - g_n),
/// omega_en_n the transport rate, omega_ie_n and g_n at the IMU's latitude and height
/// (local_earth_at()); these are the NED mechanization equations solved for the sensor, so a
/// strapdown in NED integrates the increments back to the truth up to its own errors. Each
/// increment is the integral over its interval by 3-point Gauss-Legendre on sub-steps of at most 1
/// ms, so coning and sculling are in the data (a maneuver's start and end, where its angular
/// acceleration jumps, are integrated to O(jump * substep^2)). On a static trajectory the
/// increments are the constant rates times the interval. Errors: constant biases, white noise per
/// increment (gyro sigma ARW * sqrt(dt), accel sigma density * sqrt(dt), the convention of
/// SimFrameGenerator), then quantisation of each channel's running sum to its quantum (outputs are
/// the differences of consecutive quantised sums: integer counts, no drift). Draw order per
/// increment: gyro X, Y, Z, accel X, Y, Z, then, only when configured, the coloured noise
/// (rate random walk X, Y, Z; gyro Gauss-Markov X, Y, Z; accel Gauss-Markov X, Y, Z), so a
/// model without it gives the same data as before it existed. The Gauss-Markov states start
/// from their steady-state distribution (drawn at construction when configured).
class IncrementGenerator {
 public:
  /// Throws SourceError naming the field and its allowed range.
  IncrementGenerator(const Trajectory& trajectory, double lat_deg, double height_m, double rate_hz,
                     const ImuErrorModel& errors);

  /// The next increment with errors. Never throws.
  [[nodiscard]] ImuIncrement next() noexcept;
  /// The next increment without errors (advances the same counter as next(); draws nothing).
  [[nodiscard]] ImuIncrement next_error_free() noexcept;
  /// The exact increment of interval `index` ([index, index + 1] / rate). Never throws.
  [[nodiscard]] ImuIncrement exact(std::uint64_t index) const noexcept;

  [[nodiscard]] const TrajectoryModel& model() const noexcept { return model_; }
  [[nodiscard]] double rate_hz() const noexcept { return rate_hz_; }
  /// Increments produced so far.
  [[nodiscard]] std::uint64_t count() const noexcept { return count_; }
  /// Earth rate in NED [rad/s] and normal gravity in NED (down positive) [m/s^2].
  [[nodiscard]] const Eigen::Vector3d& omega_ie_n_rad_s() const noexcept { return omega_ie_n_; }
  [[nodiscard]] const Eigen::Vector3d& g_n_m_s2() const noexcept { return g_n_; }

  /// Angular rate and specific force in the body at time t_s (error free). With travel the
  /// earth terms are those at the IMU position at t_s.
  void body_rates(double t_s, Eigen::Vector3d& omega_ib_b_rad_s,
                  Eigen::Vector3d& f_b_m_s2) const noexcept;

 private:
  TrajectoryModel model_;
  double lat_deg_ = 0.0;  // origin
  double height_m_ = 0.0;
  bool travels_ = false;
  double rate_hz_ = 0.0;
  double dt_s_ = 0.0;
  int substeps_ = 1;
  bool static_ = false;
  Eigen::Vector3d static_dtheta_rad_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d static_dv_m_s_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_ie_n_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d g_n_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_rad_ = Eigen::Vector3d::Zero();  // per increment
  Eigen::Vector3d accel_bias_m_s_ = Eigen::Vector3d::Zero();
  double gyro_sigma_rad_ = 0.0;  // per increment
  double accel_sigma_m_s_ = 0.0;
  double gyro_quantum_rad_ = 0.0;
  double accel_quantum_m_s_ = 0.0;
  // Coloured noise: per-sample step sigmas [rad/s], [m/s^2], the Gauss-Markov decay per sample,
  // and the current bias states.
  double rrw_step_rad_s_ = 0.0;
  double gyro_gm_step_rad_s_ = 0.0;
  double accel_gm_step_m_s2_ = 0.0;
  double gm_decay_ = 1.0;
  Eigen::Vector3d rrw_bias_rad_s_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_gm_bias_rad_s_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_gm_bias_m_s2_ = Eigen::Vector3d::Zero();
  std::array<double, 6> sum_{};           // running unquantised sums
  std::array<std::int64_t, 6> counts_{};  // quantised sums in counts
  std::uint64_t count_ = 0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace gyrocompass::hal::sim
