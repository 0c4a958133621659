#pragma once
// The acceptance scenarios of the moving-base alignment (issue "North seeking on a moving
// base"), each drawn from a seed: attitude, phases and noise differ per seed.

#include <random>

#include "gyrocompass/common/units.hpp"
#include "scenario.hpp"

namespace gyrocompass::moving_base {

inline constexpr double kRadPerDegH = kDeg / 3600.0;  // deg/h -> rad/s

/// The ARW-only floor of one static position of T seconds (the floors) [deg]:
/// ARW / (sqrt(T) Omega_e cos(lat)), KVH 1750.
inline double floor_deg(double T_s, double lat_deg = 49.0) {
  const estimator::EarthModel earth(lat_deg, 0.0);
  const double arw = estimator::NoiseModel::kvh1750().gyro_arw_rad_sqrt_s;
  return arw / (std::sqrt(T_s) * earth.earth_rate_rad_s() * std::cos(lat_deg * kDeg)) / kDeg;
}

/// Random heading in [0, 360), pitch and roll in [-15, 15] deg.
inline void random_attitude(std::mt19937_64& rng, hal::sim::Trajectory& t) {
  std::uniform_real_distribution<double> heading(0.0, 360.0);
  std::uniform_real_distribution<double> tilt(-15.0, 15.0);
  t.heading_deg = heading(rng);
  t.pitch_deg = tilt(rng);
  t.roll_deg = tilt(rng);
}

/// The filter configured as for a calibrated KVH 1750: bias prior `prior_deg_h`.
inline estimator::FilterConfig filter_config(double prior_deg_h, double window_s) {
  estimator::FilterConfig c;
  c.window_s = window_s;
  c.gyro_bias_prior_rad_s = prior_deg_h * kRadPerDegH;
  return c;
}

/// The simulated accelerometer bias, per axis, drawn from the filter's prior.
inline void draw_accel_bias_from_prior(std::mt19937_64& rng, Scenario& s) {
  std::normal_distribution<double> accel_bias_mg(
      0.0, s.filter.accel_bias_prior_m_s2 / common::kStandardGravity_m_s2 * 1e3);
  for (double& b : s.errors.accel_bias_mg) b = accel_bias_mg(rng);
}

/// Still base, random attitude; the gyro bias left after calibration is drawn from the prior.
inline Scenario still(std::uint64_t seed, double duration_s, double prior_deg_h = 0.01) {
  std::mt19937_64 rng(seed * 7919 + 11);
  Scenario s;
  s.name = "still";
  random_attitude(rng, s.trajectory);
  std::normal_distribution<double> bias(0.0, prior_deg_h);
  for (double& b : s.errors.gyro_bias_deg_h) b = bias(rng);
  s.errors.seed = seed;
  s.duration_s = duration_s;
  s.filter = filter_config(prior_deg_h, 30.0);
  // The accelerometer bias is drawn from the filter's prior too, so that the attitude NEES
  // (tilt included) tests the covariance against errors of the size it claims.
  draw_accel_bias_from_prior(rng, s);
  return s;
}

/// The sway of the issue: roll 2 deg / 7 s, pitch 1 deg / 9 s, yaw 0.5 deg / 15 s, heave
/// 0.3 m / 6 s, IMU 1.1 m from the centre of rotation; random attitude and phases.
inline Scenario sway(std::uint64_t seed, double duration_s, double prior_deg_h = 0.01) {
  Scenario s = still(seed, duration_s, prior_deg_h);
  s.name = "sway";
  std::mt19937_64 rng(seed * 104729 + 3);
  std::uniform_real_distribution<double> phase(-180.0, 180.0);
  auto& t = s.trajectory;
  t.roll = {2.0, 7.0, phase(rng)};
  t.pitch = {1.0, 9.0, phase(rng)};
  t.yaw = {0.5, 15.0, phase(rng)};
  t.down = {0.3, 6.0, phase(rng)};
  t.lever_arm_b_m = Eigen::Vector3d(0.4, 0.3, -0.98);  // 1.1 m, mostly above the centre
  return s;
}

/// The same sway at 100 Hz with 0.1 arcsec/count gyro and 125 ug.s/count accel quantisation.
inline Scenario sway_100hz_quantised(std::uint64_t seed, double duration_s,
                                     double prior_deg_h = 0.01) {
  Scenario s = sway(seed, duration_s, prior_deg_h);
  s.name = "sway-100Hz-quantised";
  s.rate_hz = 100.0;
  s.float32 = false;
  s.errors.gyro_quantum_rad = 0.1 / 3600.0 * kDeg;
  s.errors.accel_quantum_m_s = 125e-6 * common::kStandardGravity_m_s2;  // 125 ug.s
  return s;
}

/// Still periods of `hold_s` separated by turns of `turns_deg` taking `turn_s` each; gyro
/// bias `bias_deg_h` on every axis, not calibrated (the filter's prior says so); the
/// accelerometer bias drawn from the filter's prior (the turns make its horizontal part
/// observable, so the tilt NEES tests that too).
inline Scenario positions(std::uint64_t seed, const std::string& name, double hold_s, double turn_s,
                          const std::vector<double>& turns_deg, double bias_deg_h = 1.0) {
  std::mt19937_64 rng(seed * 15485863 + 5);
  Scenario s;
  s.name = name;
  std::uniform_real_distribution<double> heading(0.0, 360.0);
  std::uniform_real_distribution<double> tilt(-5.0, 5.0);
  s.trajectory.heading_deg = heading(rng);
  s.trajectory.pitch_deg = tilt(rng);
  s.trajectory.roll_deg = tilt(rng);
  double t = hold_s;
  for (double angle : turns_deg) {
    s.trajectory.maneuvers.push_back({t, turn_s, angle, 0.0, 0.0});
    t += turn_s + hold_s;
  }
  s.errors.gyro_bias_deg_h = {bias_deg_h, bias_deg_h, bias_deg_h};
  s.errors.seed = seed;
  s.duration_s = t;
  s.filter = filter_config(bias_deg_h, 30.0);
  std::mt19937_64 accel_rng(seed * 104723 + 9);
  draw_accel_bias_from_prior(accel_rng, s);
  return s;
}

inline Scenario two_position(std::uint64_t seed) {
  return positions(seed, "two-position", 150.0, 20.0, {180.0});
}
inline Scenario four_position(std::uint64_t seed) {
  return positions(seed, "four-position", 150.0, 20.0, {90.0, 90.0, 90.0});
}
/// Three times back and forth (six 180-degree turns) within 10 minutes.
inline Scenario maytag(std::uint64_t seed) {
  return positions(seed, "maytag", 60.0, 20.0, {180.0, -180.0, 180.0, -180.0, 180.0, -180.0});
}
/// One position with the uncalibrated 1 deg/h bias (the case north finding fixes).
inline Scenario one_position_uncalibrated(std::uint64_t seed) {
  return positions(seed, "one-position-1deg/h", 320.0, 20.0, {});
}

/// Still base with engine vibration: 0.02 deg angular vibration at 30 Hz and 25 Hz on roll and
/// pitch, 20 um at 45 Hz in heave (1.6 m/s^2 peak), not in the noise model.
inline Scenario vibration(std::uint64_t seed, double duration_s) {
  Scenario s = still(seed, duration_s);
  s.name = "still-vibration";
  std::mt19937_64 rng(seed * 7 + 1);
  std::uniform_real_distribution<double> phase(-180.0, 180.0);
  s.trajectory.roll = {0.02, 1.0 / 30.0, phase(rng)};
  s.trajectory.pitch = {0.02, 1.0 / 25.0, phase(rng)};
  s.trajectory.down = {20e-6, 1.0 / 45.0, phase(rng)};
  return s;
}

/// Still base whose data are noisier or quieter than the filter is told: ARW and accelerometer
/// noise `factor` times the KVH 1750's, the filter configured for the KVH 1750 (issue 14: what
/// the sigma does when the noise configuration is wrong).
inline Scenario noise_mismatch(std::uint64_t seed, double duration_s, double factor) {
  Scenario s = still(seed, duration_s);
  s.name = "noise-mismatch";
  s.errors.arw_deg_sqrt_h *= factor;
  s.errors.accel_noise_mg_sqrt_hz *= factor;
  return s;
}

/// Still base with coloured noise the filter does not model: bias instability at the KVH 1750
/// datasheet's level (0.05 deg/h, 0.05 mg; Gauss-Markov, 300 s) and a gyro rate random walk of
/// 0.02 deg/h/sqrt(h), over the calibrated residual biases; the filter keeps its white model.
inline Scenario coloured_noise(std::uint64_t seed, double duration_s) {
  Scenario s = still(seed, duration_s);
  s.name = "coloured-noise";
  s.errors.gyro_bias_instability_deg_h = 0.05;
  s.errors.accel_bias_instability_mg = 0.05;
  s.errors.bias_correlation_time_s = 300.0;
  s.errors.gyro_rrw_deg_h_sqrt_h = 0.02;
  return s;
}

/// Navigation without aiding (issue 12's first acceptance case): `still_s` still, then
/// `moving_s` of maneuvers: yaw turns of up to 180 deg (random sign and size, 15-30 s each,
/// one every 60 s) with a roll sway of 1 deg at 7 s made of smooth +/-2 deg roll swings, the
/// IMU 1.1 m from the centre of rotation, and a surge oscillation of +/-0.1 m/s at 12 s (about
/// +/-0.2 m back and forth along the heading). Calibrated gyro (prior 0.01 deg/h).
inline Scenario maneuvers(std::uint64_t seed, double still_s = 300.0, double moving_s = 600.0,
                          double prior_deg_h = 0.01, bool surge = true) {
  Scenario s = still(seed, still_s + moving_s, prior_deg_h);
  s.name = "maneuvers";
  std::mt19937_64 rng(seed * 9973 + 17);
  std::uniform_real_distribution<double> turn(45.0, 180.0);
  std::uniform_real_distribution<double> turn_s(15.0, 30.0);
  std::bernoulli_distribution left(0.5);
  auto& t = s.trajectory;
  t.lever_arm_b_m = Eigen::Vector3d(0.4, 0.3, -0.98);
  for (double start = still_s + 10.0; start + 30.0 < still_s + moving_s; start += 60.0) {
    const double angle = turn(rng) * (left(rng) ? -1.0 : 1.0);
    t.maneuvers.push_back({start, turn_s(rng), angle, 0.0, 0.0});
  }
  // Roll sway: +1, then -2, +2, ... each over half a 7 s period, back to 0 at the end.
  double sign = 1.0;
  double roll = 0.0;
  for (double start = still_s; start + 3.5 <= still_s + moving_s - 3.5; start += 3.5) {
    const double target = sign;
    t.maneuvers.push_back({start, 3.5, 0.0, 0.0, target - roll});
    roll = target;
    sign = -sign;
  }
  t.maneuvers.push_back({still_s + moving_s - 3.5, 3.5, 0.0, 0.0, -roll});
  if (!surge) return s;
  // Surge: +0.1, then -0.2, +0.2, ... m/s each over half a 12 s period, back to 0 at the end.
  constexpr double kSurge_m_s = 0.1;
  double speed = 0.0;
  sign = 1.0;
  for (double start = still_s; start + 6.0 <= still_s + moving_s - 6.0; start += 6.0) {
    t.speed_changes.push_back({start, 6.0, sign * kSurge_m_s - speed});
    speed = sign * kSurge_m_s;
    sign = -sign;
  }
  t.speed_changes.push_back({still_s + moving_s - 6.0, 6.0, -speed});
  return s;
}

/// Still, then a 30-degree pitch change over 5 s at 15 s, still to the end.
inline Scenario tilt_change(std::uint64_t seed, double duration_s = 60.0) {
  Scenario s = still(seed, duration_s);
  s.name = "tilt-30deg";
  s.trajectory.pitch_deg = std::clamp(s.trajectory.pitch_deg, -15.0, 15.0) - 15.0;
  s.trajectory.maneuvers.push_back({15.0, 5.0, 0.0, 30.0, 0.0});
  return s;
}

/// DVL-aided survey (issue 12): `still_s` still, then legs of `leg_s` at 1 m/s joined by
/// 180-degree turns of 40 s (speed kept), a 20 m dive in the first leg, random heading; gyro
/// bias `bias_deg_h` per axis (random sign), not calibrated (the filter's prior says so);
/// DVL 5 Hz, 1 cm/s noise, 0.2 % scale error, 0.05 deg misalignment, a 30 s loss of bottom lock
/// in the second leg and 1 % outliers; depth sensor 10 Hz, 1 cm.
inline Scenario survey(std::uint64_t seed, double still_s = 120.0, double leg_s = 600.0,
                       int legs = 6, double bias_deg_h = 1.0) {
  std::mt19937_64 rng(seed * 31337 + 7);
  Scenario s;
  s.name = "dvl-survey";
  std::uniform_real_distribution<double> heading(0.0, 360.0);
  std::uniform_real_distribution<double> tilt(-3.0, 3.0);
  std::bernoulli_distribution negative(0.5);
  auto& t = s.trajectory;
  t.heading_deg = heading(rng);
  t.pitch_deg = tilt(rng);
  t.roll_deg = tilt(rng);
  t.speed_changes.push_back({still_s, 20.0, 1.0});
  t.depth_changes.push_back({still_s + 30.0, 60.0, 20.0});
  constexpr double kTurn_s = 40.0;
  double start = still_s + leg_s;
  for (int leg = 1; leg < legs; ++leg) {
    t.maneuvers.push_back({start, kTurn_s, leg % 2 == 1 ? 180.0 : -180.0, 0.0, 0.0});
    start += kTurn_s + leg_s;
  }
  for (double& b : s.errors.gyro_bias_deg_h) b = negative(rng) ? -bias_deg_h : bias_deg_h;
  s.errors.seed = seed;
  s.duration_s = start;
  s.filter = filter_config(bias_deg_h, 30.0);
  hal::sim::DvlModel dvl;
  dvl.noise_m_s = 0.01;
  dvl.scale_error = 0.002;
  dvl.misalignment_deg = Eigen::Vector3d(0.05, -0.05, 0.05);
  dvl.lever_arm_b_m = Eigen::Vector3d(-0.5, 0.0, 0.3);
  dvl.dropouts.push_back({still_s + leg_s + kTurn_s + 200.0, 30.0});
  dvl.outlier_fraction = 0.01;
  s.dvl = dvl;
  s.filter.aiding.dvl_lever_arm_b_m = dvl.lever_arm_b_m;
  hal::sim::DepthSensorModel depth;
  depth.noise_m = 0.01;
  s.depth = depth;
  return s;
}

}  // namespace gyrocompass::moving_base
