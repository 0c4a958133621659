#include "gyrocompass/estimator/alignment/filter_aligner.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "gyrocompass/common/range.hpp"
#include "gyrocompass/common/units.hpp"
#include "gyrocompass/estimator/alignment/heading_uncertainty.hpp"
#include "gyrocompass/estimator/alignment/triad.hpp"

namespace gyrocompass::estimator {
namespace {

using S = ErrorState;
using Matrix3x15 = ErrorStateFilter::Matrix3x15;

using common::kRadPerDeg;
constexpr double kNsPerS = 1e9;
// Chi-square, 3 degrees of freedom and 1, 0.1 % false alarm.
constexpr double kGate3Dof = 16.27;
constexpr double kGate1Dof = 10.83;
// This many pings in a row refused by the gate (2 s at 5 Hz) mean the filter's velocity, not
// the DVL, is wrong (after a long loss of bottom lock): the velocity restarts from the DVL.
constexpr std::uint32_t kMaxRejectedPings = 10;
// Time constant of the mean DVL velocity that decides whether the vehicle travels [s], and
// how far a ping may stray from it before it is left out as an outlier [sigma] (three in a
// row are taken: the vehicle changed its speed).
constexpr double kDvlMeanTau_s = 1.0;
constexpr double kDvlMeanOutlierSigma = 10.0;
// This many position-hold updates in a row refused by the gate mean the base travels (no sway
// moves the centre away from its anchor like that): the hold is given up until the base is
// still, and the velocity, pulled towards zero by the hold meanwhile, gets this sigma [m/s].
constexpr std::uint32_t kMaxRejectedPositionHolds = 4;
constexpr double kTravelVelocitySigma_m_s = 1.0;
// Velocity sigma added when it restarts from a ping [m/s].
constexpr double kVelocityRestartSigma_m_s = 0.05;
// A NIS above this (per update) counts as this much in the noise-scale average (outliers).
constexpr double kNisCap = 60.0;
// The noise-scale average starts as a running mean with the prior counted as this many
// updates, and becomes exponential with kNoiseScaleTau_s once it has seen that much data.
constexpr double kNoiseScalePriorUpdates = 10.0;
// Time constants of the noise-scale average and of the position residual statistics [s].
constexpr double kNoiseScaleTau_s = 20.0;
constexpr double kPositionStatsTau_s = 30.0;
// Prior of the sway amplitude for the position-hold sigma before residuals exist [m].
constexpr double kPositionPrior_m = 0.1;
// The first seconds of data are kept and the filter is run over them again from a better
// starting attitude (its own estimate carried back), every so often, until this much data.
constexpr double kRelinearizeEvery_s = 10.0;
constexpr double kRelinearizeUntil_s = 60.0;
// The lever arm is estimated once the heading sigma is below this [rad].
constexpr double kLeverReleaseHeadingSigma_rad = 1.0 * kRadPerDeg;
// A new position anchor after a maneuver: its sigma [m].
constexpr double kReanchorSigma_m = 10.0;
// Velocity and position sigmas when the base starts to move from still [m/s], [m].
constexpr double kFromStillVelocitySigma_m_s = 0.005;
constexpr double kFromStillPositionSigma_m = 0.005;
// ... and at the start of a moving-base alignment.
constexpr double kMovingStartVelocitySigma_m_s = 0.5;
constexpr double kMovingStartPositionSigma_m = 0.5;
// Floor of the gravity update noise [m/s^2] (unmodelled: g anomaly, accel scale).
constexpr double kGravityUpdateFloor_m_s2 = 1e-5;
// Initial tilt sigma of the fine filter [rad] and the smallest initial heading sigma.
constexpr double kInitialTiltSigma_rad = 1.0 * kRadPerDeg;
constexpr double kMinInitialHeadingSigma_rad = 2.0 * kRadPerDeg;
constexpr double kMovingCoarseHeadingSigma_rad = 10.0 * kRadPerDeg;
constexpr double kMaxHeadingStdRad = std::numbers::pi;
constexpr double kMaxTiltStdRad = std::numbers::pi / 2.0;

// Weight of a new still-block NIS in the noise-scale averages after `updates` of them, the
// block `T_s` long: a running mean at first (the prior as kNoiseScalePriorUpdates updates),
// then exponential.
double noise_scale_weight_after(double updates, double T_s) noexcept {
  return std::min(1.0, std::max(T_s / kNoiseScaleTau_s, 1.0 / (updates + kNoiseScalePriorUpdates)));
}

void require(bool ok, const char* field, double value, const char* range) {
  common::require_in_range(ok, "FilterConfig", field, value, range);
}

void validate(const FilterConfig& c) {
  require(c.window_s >= 1.0 && c.window_s <= 3600.0, "window_s", c.window_s, "[1, 3600] s");
  require(c.step_s >= 0.0005 && c.step_s <= 0.05, "step_s", c.step_s, "[0.0005, 0.05] s");
  require(c.block_s >= 0.02 && c.block_s <= 1.0 && c.block_s >= c.step_s, "block_s", c.block_s,
          "[max(0.02, step_s), 1] s");
  require(c.coarse_still_s >= 1.0 && c.coarse_still_s <= 600.0, "coarse_still_s", c.coarse_still_s,
          "[1, 600] s");
  require(c.coarse_moving_s >= 5.0 && c.coarse_moving_s <= 600.0 &&
              c.coarse_moving_s >= c.coarse_still_s,
          "coarse_moving_s", c.coarse_moving_s, "[max(5, coarse_still_s), 600] s");
  require(c.still_k_sigma >= 3.0 && c.still_k_sigma <= 100.0, "still_k_sigma", c.still_k_sigma,
          "[3, 100]");
  require(c.still_gyro_floor_rad_s >= 0.0, "still_gyro_floor_rad_s", c.still_gyro_floor_rad_s,
          "[0, inf) rad/s");
  require(c.still_accel_floor_m_s2 >= 0.0, "still_accel_floor_m_s2", c.still_accel_floor_m_s2,
          "[0, inf) m/s^2");
  require(c.maneuver_rate_rad_s > 0.0 && c.maneuver_rate_rad_s <= 1.0, "maneuver_rate_rad_s",
          c.maneuver_rate_rad_s, "(0, 1] rad/s");
  require(c.maneuver_settle_s >= 0.0 && c.maneuver_settle_s <= 60.0, "maneuver_settle_s",
          c.maneuver_settle_s, "[0, 60] s");
  require(c.position_interval_s >= 0.1 && c.position_interval_s <= 10.0, "position_interval_s",
          c.position_interval_s, "[0.1, 10] s");
  require(c.position_floor_m > 0.0 && c.position_floor_m <= 100.0, "position_floor_m",
          c.position_floor_m, "(0, 100] m");
  require(c.position_hold_max_speed_m_s > 0.0 && c.position_hold_max_speed_m_s <= 10.0,
          "position_hold_max_speed_m_s", c.position_hold_max_speed_m_s, "(0, 10] m/s");
  require(c.max_gap_s > 0.0 && c.max_gap_s <= 10.0, "max_gap_s", c.max_gap_s, "(0, 10] s");
  require(c.gravity_tolerance > 0.0 && c.gravity_tolerance <= 1.0, "gravity_tolerance",
          c.gravity_tolerance, "(0, 1]");
  require(c.noise.gyro_arw_rad_sqrt_s > 0.0 && std::isfinite(c.noise.gyro_arw_rad_sqrt_s),
          "noise.gyro_arw_rad_sqrt_s", c.noise.gyro_arw_rad_sqrt_s, "(0, inf)");
  require(c.noise.accel_vrw_m_s_sqrt_s > 0.0 && std::isfinite(c.noise.accel_vrw_m_s_sqrt_s),
          "noise.accel_vrw_m_s_sqrt_s", c.noise.accel_vrw_m_s_sqrt_s, "(0, inf)");
  require(c.gyro_bias_prior_rad_s >= 0.0 && std::isfinite(c.gyro_bias_prior_rad_s),
          "gyro_bias_prior_rad_s", c.gyro_bias_prior_rad_s, "[0, inf) rad/s");
  require(c.accel_bias_prior_m_s2 >= 0.0 && std::isfinite(c.accel_bias_prior_m_s2),
          "accel_bias_prior_m_s2", c.accel_bias_prior_m_s2, "[0, inf) m/s^2");
  require(c.gyro_bias_walk_rad_s_sqrt_s >= 0.0, "gyro_bias_walk_rad_s_sqrt_s",
          c.gyro_bias_walk_rad_s_sqrt_s, "[0, inf)");
  require(c.accel_bias_walk_m_s2_sqrt_s >= 0.0, "accel_bias_walk_m_s2_sqrt_s",
          c.accel_bias_walk_m_s2_sqrt_s, "[0, inf)");
  require(c.lever_arm_b_m.allFinite() && c.lever_arm_b_m.cwiseAbs().maxCoeff() <= 100.0,
          "lever_arm_b_m", c.lever_arm_b_m.cwiseAbs().maxCoeff(), "[-100, 100] m per axis");
  require(c.lever_arm_prior_m >= 0.0 && c.lever_arm_prior_m <= 100.0, "lever_arm_prior_m",
          c.lever_arm_prior_m, "[0, 100] m");
  const AidingConfig& a = c.aiding;
  const double orthogonality =
      (a.dvl_R_bd.transpose() * a.dvl_R_bd - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  require(a.dvl_R_bd.allFinite() && orthogonality < 1e-6 && a.dvl_R_bd.determinant() > 0.0,
          "aiding.dvl_R_bd", orthogonality, "a rotation matrix (R^T R = I within 1e-6, det +1)");
  require(a.dvl_lever_arm_b_m.allFinite() && a.dvl_lever_arm_b_m.cwiseAbs().maxCoeff() <= 100.0,
          "aiding.dvl_lever_arm_b_m", a.dvl_lever_arm_b_m.cwiseAbs().maxCoeff(),
          "[-100, 100] m per axis");
  require(a.depth_lever_arm_b_m.allFinite() && a.depth_lever_arm_b_m.cwiseAbs().maxCoeff() <= 100.0,
          "aiding.depth_lever_arm_b_m", a.depth_lever_arm_b_m.cwiseAbs().maxCoeff(),
          "[-100, 100] m per axis");
  require(a.dvl_scale_sigma >= 0.0 && a.dvl_scale_sigma <= 0.1, "aiding.dvl_scale_sigma",
          a.dvl_scale_sigma, "[0, 0.1]");
  require(a.max_age_s > 0.0 && a.max_age_s <= 5.0, "aiding.max_age_s", a.max_age_s, "(0, 5] s");
  require(a.dvl_timeout_s > 0.0 && a.dvl_timeout_s <= 600.0, "aiding.dvl_timeout_s",
          a.dvl_timeout_s, "(0, 600] s");
  require(a.still_speed_m_s >= 0.0 && a.still_speed_m_s <= 1.0, "aiding.still_speed_m_s",
          a.still_speed_m_s, "[0, 1] m/s");
  require(c.gyro_bias_rad_s.allFinite(), "gyro_bias_rad_s", c.gyro_bias_rad_s.norm(), "finite");
  require(c.accel_bias_m_s2.allFinite(), "accel_bias_m_s2", c.accel_bias_m_s2.norm(), "finite");
}

// Zeroes the rows and columns of a 3-state group and sets its variance.
void reset_group(StateMatrix& P, int index, double sigma) {
  P.block<3, S::kSize>(index, 0).setZero();
  P.block<S::kSize, 3>(0, index).setZero();
  P.block<3, 3>(index, index) = Eigen::Matrix3d::Identity() * sigma * sigma;
}

double cap(double value, double max_value) noexcept {
  return std::isfinite(value) && value >= 0.0 ? std::min(value, max_value) : max_value;
}

}  // namespace

const char* to_string(BaseMotion motion) noexcept {
  switch (motion) {
    case BaseMotion::kUnknown:
      return "unknown";
    case BaseMotion::kStill:
      return "still";
    case BaseMotion::kSwaying:
      return "swaying";
    case BaseMotion::kManeuvering:
      return "maneuvering";
    case BaseMotion::kTravelling:
      return "travelling";
  }
  return "unknown";
}

FilterAligner::FilterAligner(const FilterConfig& config, const EarthModel& earth)
    : config_(config),
      earth_(earth),
      earth_given_latitude_deg_(earth.latitude_deg()),
      earth_given_height_m_(earth.height_m()),
      coarse_(earth) {
  validate(config_);
  // Steps of the coarse stage (replayed), with room for a slower sample rate than step_s.
  replay_capacity_ = static_cast<std::size_t>(std::ceil(kRelinearizeUntil_s / config_.step_s)) + 16;
  replay_.reserve(replay_capacity_);
  block_.reserve(static_cast<std::size_t>(std::ceil(config_.block_s / config_.step_s)) + 16);
  gyro_bias_rad_s_ = config_.gyro_bias_rad_s;
  accel_bias_m_s2_ = config_.accel_bias_m_s2;
  restart();
}

void FilterAligner::restart() noexcept {
  accumulator_.reset();
  coarse_.reset();
  nav_ = StrapdownState{};
  kf_.reset(StateMatrix::Identity());
  reset_fine_state();
  replay_.clear();
  coarse_done_ = false;
  next_relinearize_s_ = 0.0;
  replaying_ = false;
  coarse_all_still_ = true;
  coarse_gyro_sum_rad_.setZero();
  coarse_accel_sum_m_s_.setZero();
  coarse_block_t_s_ = 0.0;
  coarse_block_gyro_.setZero();
  coarse_block_accel_.setZero();
  coarse_have_prev_ = false;
  anchored_ = false;
  gravity_fault_ = false;
  have_last_sample_ = false;
  have_pending_first_ = false;
  elapsed_s_ = 0.0;
  const std::uint64_t total = solution_.samples_total;
  const std::uint64_t invalid = solution_.invalid_samples;
  const std::uint32_t restarts = solution_.motion_restarts;
  solution_ = AlignmentSolution{};
  solution_.samples_total = total;
  solution_.invalid_samples = invalid;
  solution_.motion_restarts = restarts;
  have_pending_velocity_ = false;
  have_pending_depth_ = false;
  since_velocity_s_ = 1e9;
  since_depth_s_ = 1e9;
  dvl_seen_ = false;
  dvl_mean_velocity_d_m_s_.setZero();
  dvl_mean_sigma_m_s_ = 0.0;
  dvl_mean_skipped_ = 0;
  rejected_in_a_row_ = 0;
  have_depth_reference_ = false;
  position_offset_n_m_.setZero();
  position_offset_var_m2_ = 0.0;
  const AidingCounters velocity_counters = navigation_.velocity;
  const AidingCounters depth_counters = navigation_.depth;
  const std::uint32_t velocity_restarts = navigation_.velocity_restarts;
  navigation_ = NavigationSolution{};
  navigation_.velocity_restarts = velocity_restarts;
  navigation_.velocity = velocity_counters;
  navigation_.depth = depth_counters;
  const std::uint32_t status_restarts = status_.restarts;
  const std::uint32_t travel_detections = status_.travel_detections;
  const std::uint64_t rejected = status_.rejected_updates;
  status_ = FilterStatus{};
  status_.restarts = status_restarts;
  status_.travel_detections = travel_detections;
  status_.rejected_updates = rejected;
}

void FilterAligner::restart_after(const char* reason, std::int64_t t_ns) noexcept {
  restart();
  ++status_.restarts;
  ++solution_.motion_restarts;
  solution_.state = AlignmentState::kFault;
  solution_.t_ns = t_ns;
  solution_.fault_reason = reason;
}

void FilterAligner::set_earth(const EarthModel& earth) noexcept {
  earth_ = earth;
  earth_given_latitude_deg_ = earth.latitude_deg();
  earth_given_height_m_ = earth.height_m();
  earth_given_at_n_m_ = navigation_.position_n_m;
  coarse_ = InertialCoarseAligner(earth);
  if (!coarse_done_) {
    // The coarse fit depends on the place; start its integrals again from the kept steps.
    for (const StepIncrement& step : replay_) coarse_.add(step, gyro_bias_rad_s_, accel_bias_m_s2_);
  }
}

AlignmentState FilterAligner::add(const ImuMeasurement& m) noexcept {
  ++solution_.samples_total;
  if (!m.valid || !m.gyro_rad_s.allFinite() || !m.accel_m_s2.allFinite()) {
    ++solution_.invalid_samples;
    return solution_.state;
  }
  if (!have_last_sample_) {
    // The first sample's period is not known yet: it is integrated with the next interval.
    have_last_sample_ = true;
    have_pending_first_ = true;
    first_ = m;
    last_t_ns_ = m.t_ns;
    if (solution_.state == AlignmentState::kWaiting) solution_.state = AlignmentState::kCollecting;
    return solution_.state;
  }
  const double dt = static_cast<double>(m.t_ns - last_t_ns_) / kNsPerS;
  if (!(dt > 0.0) || dt > config_.max_gap_s) {
    char reason[160];
    std::snprintf(reason, sizeof reason, "data gap of %.3f s (limit %.3f s): alignment restarted",
                  dt, config_.max_gap_s);
    restart_after(reason, m.t_ns);
    have_last_sample_ = true;
    last_t_ns_ = m.t_ns;
    return solution_.state;
  }
  last_t_ns_ = m.t_ns;
  if (have_pending_first_) {
    have_pending_first_ = false;
    integrate(first_, dt);
  }
  integrate(m, dt);
  return solution_.state;
}

void FilterAligner::integrate(const ImuMeasurement& m, double dt) noexcept {
  if (accumulator_.samples() == 0) {
    samples_per_step_ = static_cast<std::uint32_t>(std::max(1L, std::lround(config_.step_s / dt)));
  }
  accumulator_.add(m.gyro_rad_s * dt, m.accel_m_s2 * dt, dt, m.t_ns);
  ++solution_.samples;
  if (accumulator_.samples() >= samples_per_step_) take_step();
}

void FilterAligner::take_step() noexcept {
  const StepIncrement step = accumulator_.take();
  elapsed_s_ += step.dt_s;
  if (!coarse_done_) {
    coarse_step(step);
  } else {
    fine_step(step);
  }
}

void FilterAligner::coarse_step(const StepIncrement& step) noexcept {
  if (replay_.size() < replay_capacity_) replay_.push_back(step);
  coarse_.add(step, gyro_bias_rad_s_, accel_bias_m_s2_);
  coarse_gyro_sum_rad_ += step.gyro_sum_rad;
  coarse_accel_sum_m_s_ += step.accel_sum_m_s;
  coarse_block_gyro_ += step.gyro_sum_rad;
  coarse_block_accel_ += step.accel_sum_m_s;
  coarse_block_t_s_ += step.dt_s;
  if (coarse_block_t_s_ >= config_.block_s * (1.0 - 1e-9)) {
    const double T = coarse_block_t_s_;
    if (!gravity_ok(coarse_block_accel_, T, step.t_end_ns)) return;
    const Eigen::Vector3d gyro = coarse_block_gyro_ / T - gyro_bias_rad_s_;
    const Eigen::Vector3d accel = coarse_block_accel_ / T - accel_bias_m_s2_;
    // Attitude unknown: a still block turns at the earth rate, and its accel does not step.
    const double gyro_limit =
        std::max(config_.still_k_sigma * config_.noise.gyro_arw_rad_sqrt_s / std::sqrt(T),
                 config_.still_gyro_floor_rad_s);
    bool still = std::abs(gyro.norm() - earth_.earth_rate_rad_s()) <= gyro_limit;
    if (coarse_have_prev_) {
      const double accel_limit =
          std::max(config_.still_k_sigma * config_.noise.accel_vrw_m_s_sqrt_s * std::sqrt(2.0 / T),
                   config_.still_accel_floor_m_s2);
      still = still && (accel - coarse_prev_accel_mean_).cwiseAbs().maxCoeff() <= accel_limit;
    }
    coarse_all_still_ = coarse_all_still_ && still;
    coarse_prev_accel_mean_ = accel;
    coarse_have_prev_ = true;
    coarse_block_t_s_ = 0.0;
    coarse_block_gyro_.setZero();
    coarse_block_accel_.setZero();
    solution_.t_ns = step.t_end_ns;
    solution_.averaging_s = elapsed_s_;
    solution_.progress = std::min(1.0, elapsed_s_ / config_.window_s);
    solution_.gyro_mean_rad_s = gyro;
    solution_.accel_mean_m_s2 = accel;
    if (solution_.state == AlignmentState::kFault && !gravity_fault_) {
      solution_.state = AlignmentState::kCollecting;
      solution_.fault_reason.clear();
    }
    status_.motion = still ? BaseMotion::kStill : BaseMotion::kSwaying;
  }
  if (!coarse_done_ && elapsed_s_ >= config_.coarse_still_s * (1.0 - 1e-3)) {
    if (!try_coarse() && replay_.size() >= replay_capacity_) {
      // Should not happen (the capacity covers coarse_moving_s); start over rather than lose
      // the start of the replay.
      restart_after("coarse alignment found no solution: alignment restarted", step.t_end_ns);
    }
  }
}

bool FilterAligner::try_coarse() noexcept {
  Eigen::Matrix3d C0;
  double heading_sigma = 0.0;
  const double horizontal_rate =
      earth_.earth_rate_rad_s() * std::cos(earth_.latitude_deg() * kRadPerDeg);
  const double bias_heading = config_.gyro_bias_prior_rad_s / std::max(horizontal_rate, 1e-9);
  if (coarse_all_still_ && elapsed_s_ >= config_.coarse_still_s * (1.0 - 1e-3)) {
    const double T = elapsed_s_;
    const auto triad = triad_attitude(coarse_accel_sum_m_s_ / T - accel_bias_m_s2_,
                                      coarse_gyro_sum_rad_ / T - gyro_bias_rad_s_,
                                      earth_.gravity_n_m_s2(), earth_.omega_ie_n_rad_s());
    if (!triad) return false;
    C0 = triad->R_nb;
    const AttitudeUncertainty u =
        predict_uncertainty(config_.noise, T, earth_.latitude_deg() * kRadPerDeg,
                            earth_.gravity_m_s2(), earth_.earth_rate_rad_s());
    heading_sigma = std::hypot(3.0 * u.heading_std_rad, 3.0 * bias_heading);
    status_.coarse_from_still = true;
  } else if (elapsed_s_ >= config_.coarse_moving_s * (1.0 - 1e-3)) {
    const auto C = coarse_.initial_attitude();
    if (!C) return false;
    C0 = *C;
    heading_sigma = std::hypot(kMovingCoarseHeadingSigma_rad, 3.0 * bias_heading);
    status_.coarse_from_still = false;
  } else {
    return false;
  }
  heading_sigma = std::clamp(heading_sigma, kMinInitialHeadingSigma_rad, 30.0 * kRadPerDeg);
  coarse_heading_sigma_rad_ = heading_sigma;
  coarse_done_ = true;
  status_.coarse_done = true;
  next_relinearize_s_ = elapsed_s_ + kRelinearizeEvery_s;
  start_fine(C0);
  return true;
}

void FilterAligner::reset_fine_state() noexcept {
  gyro_bias_rad_s_ = config_.gyro_bias_rad_s;
  accel_bias_m_s2_ = config_.accel_bias_m_s2;
  lever_arm_b_m_ = config_.lever_arm_b_m;
  block_.clear();
  block_t_s_ = 0.0;
  prev_block_still_ = false;
  in_static_mode_ = false;
  have_prev_accel_ = false;
  since_maneuver_s_ = 1e9;
  since_position_update_s_ = 0.0;
  holding_place_ = true;
  position_rejected_in_a_row_ = 0;
  pos_z2_ = Eigen::Vector3d::Constant(kPositionPrior_m * kPositionPrior_m);
  gyro_nis_ewma_ = 3.0;
  accel_nis_ewma_ = 3.0;
  noise_updates_ = 0.0;
  gravity_check_s_ = 0.0;
  gravity_check_sum_.setZero();
}

void FilterAligner::start_fine(const Eigen::Matrix3d& C0, bool keep_noise_scale) noexcept {
  const bool still = status_.coarse_from_still;
  nav_ = StrapdownState{};
  nav_.q_nb = Eigen::Quaterniond(C0);
  nav_.q_nb.normalize();
  const double gyro_nis = gyro_nis_ewma_;
  const double accel_nis = accel_nis_ewma_;
  const double noise_updates = noise_updates_;
  reset_fine_state();
  if (keep_noise_scale && std::isfinite(gyro_nis) && std::isfinite(accel_nis)) {
    // A re-run over the kept data starts with the noise the data have shown so far: from the
    // prior, the first tens of seconds of noisier data than configured would again count as
    // precise, and that information would stay in P (2 x the configured noise: sigma/RMS 0.55
    // at 30 s and 0.82 at 300 s).
    gyro_nis_ewma_ = gyro_nis;
    accel_nis_ewma_ = accel_nis;
    noise_updates_ = noise_updates;
  }
  heading_feedback_rad_ = 0.0;
  // Navigation counts from here (again, after a re-linearisation); so does the earth model's
  // movement.
  earth_given_latitude_deg_ = earth_.latitude_deg();
  earth_given_height_m_ = earth_.height_m();
  earth_given_at_n_m_.setZero();
  position_offset_n_m_.setZero();
  position_offset_var_m2_ = 0.0;
  navigation_.distance_m = 0.0;
  have_depth_reference_ = false;
  status_.still_s = 0.0;
  status_.moving_s = 0.0;

  const double h = coarse_heading_sigma_rad_;
  StateMatrix P0 = StateMatrix::Zero();
  P0.block<3, 3>(S::kPhi, S::kPhi).diagonal() << kInitialTiltSigma_rad * kInitialTiltSigma_rad,
      kInitialTiltSigma_rad * kInitialTiltSigma_rad, h * h;
  const double v0 = still ? kFromStillVelocitySigma_m_s : kMovingStartVelocitySigma_m_s;
  const double p0 = still ? kFromStillPositionSigma_m : kMovingStartPositionSigma_m;
  P0.block<3, 3>(S::kVel, S::kVel).diagonal().setConstant(v0 * v0);
  // The lever arm is held at its configured value until the heading is good (see
  // release_lever_arm): estimated together with a heading error of degrees, the product of
  // the two errors is not small and the filter would believe a wrong heading.
  lever_released_ = false;
  P0.block<3, 3>(S::kGyroBias, S::kGyroBias)
      .diagonal()
      .setConstant(config_.gyro_bias_prior_rad_s * config_.gyro_bias_prior_rad_s);
  P0.block<3, 3>(S::kAccelBias, S::kAccelBias)
      .diagonal()
      .setConstant(config_.accel_bias_prior_m_s2 * config_.accel_bias_prior_m_s2);
  kf_.reset(P0);
  anchor_position(p0);
  anchored_ = true;
  // Replay the kept steps through the fine filter from the first one.
  replaying_ = true;
  for (const StepIncrement& step : replay_) fine_step(step);
  replaying_ = false;
}

void FilterAligner::relinearize() noexcept {
  // The attitude at the first kept step implied by the current estimate: the gyros (with the
  // current bias) carry it back, the earth's rotation is taken out:
  // C_nb(0) = C_n0n(T) C_nb(T) C_b0b(T)^T, over the steps the filter has processed.
  const std::size_t processed = replay_.size() - block_.size();
  Eigen::Quaterniond q_b0b = Eigen::Quaterniond::Identity();
  double T = 0.0;
  for (std::size_t i = 0; i < processed; ++i) {
    const StepIncrement& step = replay_[i];
    q_b0b = q_b0b * step.dq * quaternion_from_rotation_vector(-gyro_bias_rad_s_ * step.dt_s);
    T += step.dt_s;
  }
  const Eigen::Matrix3d C_n0n =
      quaternion_from_rotation_vector(earth_.omega_ie_n_rad_s() * T).toRotationMatrix();
  Eigen::Matrix3d C0 = C_n0n * nav_.q_nb.toRotationMatrix() * q_b0b.toRotationMatrix().transpose();
  const Eigen::Quaterniond q0(C0);
  start_fine(q0.normalized().toRotationMatrix(), true);
  ++status_.relinearizations;
}

void FilterAligner::fine_step(const StepIncrement& step) noexcept {
  if (!replaying_) {
    // Keep the start of the data for re-linearisation, then let it go.
    if (next_relinearize_s_ > 0.0 && replay_.size() < replay_capacity_) {
      replay_.push_back(step);
    } else {
      replay_.clear();
      next_relinearize_s_ = 0.0;
    }
  }
  if (block_.size() < block_.capacity()) block_.push_back(step);
  block_t_s_ += step.dt_s;
  if (block_t_s_ >= config_.block_s * (1.0 - 1e-9) || block_.size() >= block_.capacity()) {
    process_block();
    block_.clear();
    block_t_s_ = 0.0;
    if (!replaying_ && next_relinearize_s_ > 0.0 && elapsed_s_ >= next_relinearize_s_) {
      next_relinearize_s_ += kRelinearizeEvery_s;
      relinearize();
    }
  }
}

bool FilterAligner::gravity_ok(const Eigen::Vector3d& accel_sum_m_s, double T,
                               std::int64_t t_ns) noexcept {
  gravity_check_sum_ += accel_sum_m_s;
  gravity_check_s_ += T;
  if (gravity_check_s_ < 1.0) return true;
  const double measured = (gravity_check_sum_ / gravity_check_s_ - accel_bias_m_s2_).norm();
  const double g = earth_.gravity_m_s2();
  gravity_check_s_ = 0.0;
  gravity_check_sum_.setZero();
  if (std::abs(measured - g) <= config_.gravity_tolerance * g) {
    gravity_fault_ = false;
    return true;
  }
  char reason[200];
  std::snprintf(reason, sizeof reason,
                "mean specific force %.4g m/s^2 over 1 s differs from normal gravity %.6g m/s^2 "
                "by more than %.0f %% (check units and sensor): alignment restarted",
                measured, g, 100.0 * config_.gravity_tolerance);
  restart_after(reason, t_ns);
  gravity_fault_ = true;  // kept until a second of data passes the check
  return false;
}

bool FilterAligner::block_is_still(const Eigen::Vector3d& gyro_mean,
                                   const Eigen::Vector3d& accel_mean, double T) const noexcept {
  const Eigen::Matrix3d C_nb = nav_.q_nb.toRotationMatrix();
  const Eigen::Vector3d predicted = C_nb.transpose() * earth_.omega_ie_n_rad_s() + gyro_bias_rad_s_;
  const double gyro_sigma =
      config_.noise.gyro_arw_rad_sqrt_s * std::sqrt(std::max(1.0, gyro_nis_ewma_ / 3.0) / T);
  const double gyro_limit =
      std::max(config_.still_k_sigma * gyro_sigma, config_.still_gyro_floor_rad_s);
  if ((gyro_mean - predicted).cwiseAbs().maxCoeff() > gyro_limit) return false;
  if (!have_prev_accel_) return true;
  const double accel_sigma = config_.noise.accel_vrw_m_s_sqrt_s *
                             std::sqrt(2.0 * std::max(1.0, accel_nis_ewma_ / 3.0) / T);
  const double accel_limit =
      std::max(config_.still_k_sigma * accel_sigma, config_.still_accel_floor_m_s2);
  return (accel_mean - prev_accel_mean_).cwiseAbs().maxCoeff() <= accel_limit;
}

void FilterAligner::process_block() noexcept {
  double T = 0.0;
  Eigen::Vector3d gyro_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_sum = Eigen::Vector3d::Zero();
  for (const StepIncrement& step : block_) {
    T += step.dt_s;
    gyro_sum += step.gyro_sum_rad;
    accel_sum += step.accel_sum_m_s;
  }
  if (!(T > 0.0)) return;
  const std::int64_t t_end_ns = block_.back().t_end_ns;
  const Eigen::Vector3d gyro_mean = gyro_sum / T;
  const Eigen::Vector3d accel_mean = accel_sum / T;

  if (!gravity_ok(accel_sum, T, t_end_ns)) return;

  // A DVL that sees the vehicle travel overrules an IMU that cannot tell a steady straight run
  // from standing still.
  const bool still = !travelling() && block_is_still(gyro_mean, accel_mean, T);
  if (still && prev_block_still_) {
    static_block(gyro_mean, accel_mean, T);
    status_.motion = BaseMotion::kStill;
    status_.still_s += T;
  } else {
    // The block is mechanized; decide afterwards whether it was a maneuver.
    moving_block(T, false);
    status_.moving_s += T;
  }
  since_velocity_s_ += T;
  since_depth_s_ += T;
  aiding_updates(t_end_ns, gyro_mean);
  prev_block_still_ = still;
  prev_accel_mean_ = accel_mean;
  have_prev_accel_ = true;
  solution_.t_ns = t_end_ns;
  solution_.gyro_mean_rad_s = gyro_mean - gyro_bias_rad_s_;
  solution_.accel_mean_m_s2 = accel_mean - accel_bias_m_s2_;
  update_solution();
}

void FilterAligner::static_block(const Eigen::Vector3d& gyro_mean,
                                 const Eigen::Vector3d& accel_mean, double T) noexcept {
  in_static_mode_ = true;
  // Still again: the base holds a place (a new anchor when it moves off).
  holding_place_ = true;
  position_rejected_in_a_row_ = 0;
  nav_.v_n_m_s.setZero();
  // The attitude is held: only the biases wander.
  StateMatrix Qd = StateMatrix::Zero();
  Qd.block<3, 3>(S::kGyroBias, S::kGyroBias)
      .diagonal()
      .setConstant(config_.gyro_bias_walk_rad_s_sqrt_s * config_.gyro_bias_walk_rad_s_sqrt_s * T);
  Qd.block<3, 3>(S::kAccelBias, S::kAccelBias)
      .diagonal()
      .setConstant(config_.accel_bias_walk_m_s2_sqrt_s * config_.accel_bias_walk_m_s2_sqrt_s * T);
  kf_.propagate(StateMatrix::Identity(), Qd);

  const Eigen::Matrix3d C_bn = nav_.q_nb.toRotationMatrix().transpose();
  const Eigen::Vector3d& w_ie = earth_.omega_ie_n_rad_s();
  const Eigen::Vector3d f_n = -earth_.gravity_n_m_s2();

  // Earth rate: z = mean gyro - b - C_bn w_ie = dbg + C_bn [w_ie x] phi.
  {
    Matrix3x15 H = Matrix3x15::Zero();
    H.block<3, 3>(0, S::kPhi) = C_bn * skew(w_ie);
    H.block<3, 3>(0, S::kGyroBias).setIdentity();
    const double arw = config_.noise.gyro_arw_rad_sqrt_s;
    const double scale = std::max(1.0, gyro_nis_ewma_ / 3.0);
    const Eigen::Matrix3d R = Eigen::Matrix3d::Identity() * (arw * arw * scale / T);
    const Eigen::Vector3d z = gyro_mean - gyro_bias_rad_s_ - C_bn * w_ie;
    const bool ok = kf_.update(z, H, R, kGate3Dof * scale);
    noise_updates_ += 1.0;
    const double a = noise_scale_weight_after(noise_updates_, T);
    gyro_nis_ewma_ += a * (std::min(kf_.last_nis() * scale, kNisCap) - gyro_nis_ewma_);
    if (!ok) ++status_.rejected_updates;
  }
  // Gravity: z = mean accel - b_a - C_bn f_n = dba + C_bn [f_n x] phi, the Jacobian at the
  // attitude without the heading corrections (bias_jacobian_attitude).
  {
    Matrix3x15 H = Matrix3x15::Zero();
    H.block<3, 3>(0, S::kPhi) = bias_jacobian_attitude(C_bn.transpose()).transpose() * skew(f_n);
    H.block<3, 3>(0, S::kAccelBias).setIdentity();
    const double vrw = config_.noise.accel_vrw_m_s_sqrt_s;
    const double scale = std::max(1.0, accel_nis_ewma_ / 3.0);
    const Eigen::Matrix3d R =
        Eigen::Matrix3d::Identity() *
        (vrw * vrw * scale / T + kGravityUpdateFloor_m_s2 * kGravityUpdateFloor_m_s2);
    const Eigen::Vector3d z = accel_mean - accel_bias_m_s2_ - C_bn * f_n;
    const bool ok = kf_.update(z, H, R, kGate3Dof * scale);
    const double a = noise_scale_weight_after(noise_updates_, T);
    accel_nis_ewma_ += a * (std::min(kf_.last_nis() * scale, kNisCap) - accel_nis_ewma_);
    if (!ok) ++status_.rejected_updates;
  }
  feed_back();
  nav_.v_n_m_s.setZero();
}

void FilterAligner::moving_block(double T, bool /*maneuvering*/) noexcept {
  StateMatrix& P = kf_.covariance();
  if (in_static_mode_) {
    // The base starts to move from still: velocity zero and position the anchor, both known.
    in_static_mode_ = false;
    nav_.v_n_m_s.setZero();
    // With a DVL, "still" means below its travel threshold: the vehicle may already creep.
    reset_group(P, S::kVel,
                dvl_seen_ ? std::max(kFromStillVelocitySigma_m_s, config_.aiding.still_speed_m_s)
                          : kFromStillVelocitySigma_m_s);
    anchor_position(kFromStillPositionSigma_m);
    since_position_update_s_ = 0.0;
  }
  const Eigen::Matrix3d C_start = nav_.q_nb.toRotationMatrix();
  // The transport rate only when the velocity is known: from an unaided velocity it would add
  // the velocity's error to the attitude.
  const Eigen::Vector3d w_en =
      velocity_aided() ? earth_.transport_rate_n_rad_s(nav_.v_n_m_s) : Eigen::Vector3d::Zero();
  const Eigen::Vector3d p_before = nav_.p_n_m;
  const Eigen::Vector3d v_before = nav_.v_n_m_s;
  for (const StepIncrement& step : block_) {
    // The specific force in NED is not needed: in the invariant velocity error only gravity
    // couples the attitude into the velocity.
    nav_.propagate(step, gyro_bias_rad_s_, accel_bias_m_s2_, earth_.omega_ie_n_rad_s(),
                   earth_.gravity_n_m_s2(), w_en);
  }
  navigation_.distance_m += (nav_.p_n_m - p_before).head<2>().norm();
  const Eigen::Matrix3d C_end = nav_.q_nb.toRotationMatrix();
  const Eigen::Matrix3d C_mid = 0.5 * (C_start + C_end);

  // Rotation relative to NED over the block: a turn or a tilt change pauses position aiding.
  const double turned_rad = Eigen::AngleAxisd(C_start.transpose() * C_end).angle();
  if (turned_rad / T > config_.maneuver_rate_rad_s) {
    since_maneuver_s_ = 0.0;
  } else {
    since_maneuver_s_ += T;
  }
  const bool maneuvering = since_maneuver_s_ < config_.maneuver_settle_s;
  status_.motion = maneuvering ? BaseMotion::kManeuvering : BaseMotion::kSwaying;

  // The velocity error is the invariant one, w = v_est - C_nb_est C_bn v (ErrorState): a
  // heading error rotates the estimated velocity without being a velocity error, so the
  // vehicle's own acceleration does not couple heading into w and a DVL, which measures the
  // body velocity, cannot see the heading (only gravity, earth rate and the north speed can).
  // w' = -[g x] phi - [v x][omega_ie x] phi + [v x] C b_g + C b_a - [(2 omega_ie + omega_en) x] w
  // and the position error, additive: p' = w + [v x] phi.
  const Eigen::Vector3d& w_ie = earth_.omega_ie_n_rad_s();
  const Eigen::Matrix3d v_mid = skew(0.5 * (v_before + nav_.v_n_m_s));
  StateMatrix F = StateMatrix::Zero();
  F.block<3, 3>(S::kPhi, S::kPhi) = -skew(w_ie + w_en);
  F.block<3, 3>(S::kPhi, S::kGyroBias) = -C_mid;
  F.block<3, 3>(S::kVel, S::kPhi) = -skew(earth_.gravity_n_m_s2()) - v_mid * skew(w_ie);
  F.block<3, 3>(S::kVel, S::kVel) = -skew(2.0 * w_ie + w_en);
  F.block<3, 3>(S::kVel, S::kGyroBias) = v_mid * C_mid;
  F.block<3, 3>(S::kVel, S::kAccelBias) = bias_jacobian_attitude(C_mid);
  F.block<3, 3>(S::kPos, S::kVel).setIdentity();
  F.block<3, 3>(S::kPos, S::kPhi) = v_mid;
  const StateMatrix FT = F * T;
  const StateMatrix Phi = StateMatrix::Identity() + FT + 0.5 * FT * FT;

  const double arw2 = config_.noise.gyro_arw_rad_sqrt_s * config_.noise.gyro_arw_rad_sqrt_s *
                      std::max(1.0, gyro_nis_ewma_ / 3.0);
  const double vrw2 = config_.noise.accel_vrw_m_s_sqrt_s * config_.noise.accel_vrw_m_s_sqrt_s;
  StateMatrix Qd = StateMatrix::Zero();
  const Eigen::Matrix3d I3 = Eigen::Matrix3d::Identity();
  Qd.block<3, 3>(S::kPhi, S::kPhi) = I3 * arw2 * T;
  Qd.block<3, 3>(S::kVel, S::kVel) = I3 * vrw2 * T;
  Qd.block<3, 3>(S::kPos, S::kPos) = I3 * vrw2 * T * T * T / 3.0;
  Qd.block<3, 3>(S::kPos, S::kVel) = I3 * vrw2 * T * T / 2.0;
  Qd.block<3, 3>(S::kVel, S::kPos) = I3 * vrw2 * T * T / 2.0;
  Qd.block<3, 3>(S::kGyroBias, S::kGyroBias) =
      I3 * config_.gyro_bias_walk_rad_s_sqrt_s * config_.gyro_bias_walk_rad_s_sqrt_s * T;
  Qd.block<3, 3>(S::kAccelBias, S::kAccelBias) =
      I3 * config_.accel_bias_walk_m_s2_sqrt_s * config_.accel_bias_walk_m_s2_sqrt_s * T;
  kf_.propagate(Phi, Qd);

  if (velocity_aided() || travelling()) {
    // The vehicle may travel: the DVL aids instead of the position hold (aiding_updates).
    anchored_ = false;
    return;
  }
  if (maneuvering) {
    anchored_ = false;
    return;
  }
  if (!holding_place_) {
    // Travelling without a DVL: free inertial until still again.
    status_.motion = BaseMotion::kTravelling;
    anchored_ = false;
    return;
  }
  if (!anchored_ && moving_after_maneuver()) {
    // A turn of a travelling vehicle turns its velocity: the gyros and accelerometers see it.
    holding_place_ = false;
    ++status_.travel_detections;
    status_.motion = BaseMotion::kTravelling;
    return;
  }
  if (!anchored_) {
    // After a maneuver the base may hold a new place: a new anchor.
    anchor_position(kReanchorSigma_m);
    anchored_ = true;
    since_position_update_s_ = 0.0;
  }
  since_position_update_s_ += T;
  if (!lever_released_ && next_relinearize_s_ == 0.0 && config_.lever_arm_prior_m > 0.0 &&
      solution_.uncertainty.heading_std_rad < kLeverReleaseHeadingSigma_rad) {
    lever_released_ = true;
    reset_group(P, S::kLever, config_.lever_arm_prior_m);
  }
  if (since_position_update_s_ >= config_.position_interval_s * (1.0 - 1e-9)) {
    position_update();
    since_position_update_s_ = 0.0;
  }
  feed_back();
}

bool FilterAligner::moving_after_maneuver() const noexcept {
  const Eigen::Vector2d v = nav_.v_n_m_s.head<2>();
  const double sigma = std::sqrt(velocity_error_covariance().topLeftCorner<2, 2>().trace());
  return v.norm() > std::max(config_.position_hold_max_speed_m_s, 3.0 * sigma);
}

Eigen::Matrix3d FilterAligner::velocity_error_covariance() const noexcept {
  // v_est - v = w + [v x] phi (the invariant velocity error and the attitude's share).
  Eigen::Matrix<double, 3, S::kSize> J = Eigen::Matrix<double, 3, S::kSize>::Zero();
  J.block<3, 3>(0, S::kVel).setIdentity();
  J.block<3, 3>(0, S::kPhi) = skew(nav_.v_n_m_s);
  return J * kf_.covariance() * J.transpose();
}

void FilterAligner::position_update() noexcept {
  // The centre of rotation holds its place: the IMU is displaced by (C - C_anchor) l, so
  // z = p_est - (C_est - C_anchor) l_est = dp - (C - C_a) dl - [((C - C_a) l) x] phi + the
  // centre's own motion (heave, drift). Only the change of C_nb since the anchor enters, which
  // keeps the product of a heading error and a lever-arm error small.
  const Eigen::Matrix3d C_change = nav_.q_nb.toRotationMatrix() - anchor_attitude_;
  const Eigen::Vector3d lever_n = C_change * lever_arm_b_m_;
  const Eigen::Vector3d z = nav_.p_n_m - lever_n;
  Matrix3x15 H = Matrix3x15::Zero();
  H.block<3, 3>(0, S::kPos).setIdentity();
  H.block<3, 3>(0, S::kLever) = -C_change;
  H.block<3, 3>(0, S::kPhi) = -skew(lever_n);
  // The centre's own motion (and what the filter does not explain), from the residuals' mean
  // square, never below the floor.
  Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const double var = std::max(config_.position_floor_m * config_.position_floor_m, pos_z2_[i]);
    R(i, i) = var;
    status_.position_sigma_m[i] = std::sqrt(R(i, i));
  }
  // The residual statistics learn from accepted residuals; a refused one may at most double
  // them (a sway larger than the prior is learnt in a few seconds; a base that travels keeps
  // being refused).
  if (kf_.update(z, H, R, kGate3Dof * 4.0)) {
    const double a = std::min(1.0, config_.position_interval_s / kPositionStatsTau_s);
    pos_z2_ += a * (z.cwiseAbs2() - pos_z2_);
    position_rejected_in_a_row_ = 0;
    return;
  }
  ++status_.rejected_updates;
  pos_z2_ = pos_z2_.cwiseMax(z.cwiseAbs2()).cwiseMin(2.0 * pos_z2_);
  if (++position_rejected_in_a_row_ < kMaxRejectedPositionHolds) return;
  holding_place_ = false;
  position_rejected_in_a_row_ = 0;
  ++status_.travel_detections;
  reset_group(kf_.covariance(), S::kVel, kTravelVelocitySigma_m_s);
}

Eigen::Matrix3d FilterAligner::bias_jacobian_attitude(const Eigen::Matrix3d& C_nb) const noexcept {
  // First-estimate Jacobian for the accelerometer bias. On a still or swaying base the tilt and
  // the horizontal accelerometer bias are seen only together (g tilt + b_a), and which
  // combination that is depends on the heading. A heading correction is not a rotation of the
  // body, but a Jacobian at the corrected attitude turns the unobservable combination with it,
  // and the filter, which measures the combination to 0.01 mg, believes it learnt tilt and
  // bias apart: the tilt sigma shrank by 15 % in 300 s while the error did not (tilt NEES 1.5
  // per axis instead of 1, 200 seeds). Undoing the corrections keeps the combination fixed;
  // real turns, which do separate them, reach the attitude through the gyros and are kept.
  // (An injection-reset Jacobian G = I +/- [phi/2 x] on the covariance instead made it worse.)
  return quaternion_from_rotation_vector(Eigen::Vector3d(0.0, 0.0, -heading_feedback_rad_))
             .toRotationMatrix() *
         C_nb;
}

void FilterAligner::feed_back() noexcept {
  const StateVector& x = kf_.estimate();
  const Eigen::Vector3d phi = x.segment<3>(S::kPhi);
  // Never re-synchronised (a re-linearisation restarts it): a sync is a spurious rotation of
  // the combination, and in the uncalibrated two-position case one every 10 deg of corrections
  // raised the tilt NEES from 3.3 to 3.7 (3 dof, 50 seeds).
  heading_feedback_rad_ += phi.z();
  const Eigen::Quaterniond correction = quaternion_from_rotation_vector(phi);
  nav_.q_nb = correction * nav_.q_nb;
  nav_.q_nb.normalize();
  // The invariant velocity error: v = Exp(phi) (v_est - w).
  nav_.v_n_m_s = correction * (nav_.v_n_m_s - x.segment<3>(S::kVel));
  // The anchor attitude carries the same (slowly varying) attitude error: correct it alike.
  anchor_attitude_ = correction.toRotationMatrix() * anchor_attitude_;
  nav_.p_n_m -= x.segment<3>(S::kPos);
  gyro_bias_rad_s_ += x.segment<3>(S::kGyroBias);
  accel_bias_m_s2_ += x.segment<3>(S::kAccelBias);
  lever_arm_b_m_ -= x.segment<3>(S::kLever);
  kf_.clear_estimate();
}

void FilterAligner::anchor_position(double sigma_m) noexcept {
  // The anchor is where the IMU is now; the centre of rotation is held from here on, so the IMU
  // moves by (C_nb - C_anchor) l as the base turns about it.
  // The navigation output keeps counting from the start: the anchor's offset and its sigma.
  const StateMatrix& P = kf_.covariance();
  position_offset_n_m_ += nav_.p_n_m;
  position_offset_var_m2_ += P.block<3, 3>(S::kPos, S::kPos).trace() / 3.0;
  nav_.p_n_m.setZero();
  anchor_attitude_ = nav_.q_nb.toRotationMatrix();
  reset_group(kf_.covariance(), S::kPos, sigma_m);
}

void FilterAligner::update_solution() noexcept {
  if (solution_.state == AlignmentState::kFault) solution_.fault_reason.clear();
  if (elapsed_s_ < config_.window_s * (1.0 - 1e-3)) {
    solution_.state = AlignmentState::kCollecting;
  } else {
    // Aligned; while the vehicle maneuvers the heading is carried by the gyros alone.
    const bool unaided =
        status_.motion == BaseMotion::kManeuvering || status_.motion == BaseMotion::kTravelling;
    solution_.state = unaided ? AlignmentState::kNavigating : AlignmentState::kAligned;
  }
  solution_.attitude_valid = true;
  const Eigen::Matrix3d C_nb = nav_.q_nb.toRotationMatrix();
  solution_.attitude = attitude_from_rotation(C_nb);
  solution_.averaging_s = elapsed_s_;
  solution_.progress = std::min(1.0, elapsed_s_ / config_.window_s);

  // Euler-angle errors from phi: the estimate is turned by -phi in NED, and a small NED
  // rotation d maps to Euler changes by A^-1 d, A = [roll axis, pitch axis, yaw axis] in NED.
  const double psi = solution_.attitude.heading_rad;
  const double theta = solution_.attitude.pitch_rad;
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d Ry = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()).toRotationMatrix();
  Eigen::Matrix3d A;
  A.col(0) = Rz * Ry * Eigen::Vector3d::UnitX();
  A.col(1) = Rz * Eigen::Vector3d::UnitY();
  A.col(2) = Eigen::Vector3d::UnitZ();
  const StateMatrix& P = kf_.covariance();
  AttitudeUncertainty& u = solution_.uncertainty;
  if (std::abs(A.determinant()) > 1e-6) {
    const Eigen::Matrix3d Ainv = A.inverse();
    u.covariance_rpy_rad2 = Ainv * P.block<3, 3>(S::kPhi, S::kPhi) * Ainv.transpose();
    u.roll_std_rad = cap(std::sqrt(u.covariance_rpy_rad2(0, 0)), kMaxTiltStdRad);
    u.pitch_std_rad = cap(std::sqrt(u.covariance_rpy_rad2(1, 1)), kMaxTiltStdRad);
    u.heading_std_rad = cap(std::sqrt(u.covariance_rpy_rad2(2, 2)), kMaxHeadingStdRad);
  } else {
    u.roll_std_rad = kMaxTiltStdRad;
    u.pitch_std_rad = kMaxTiltStdRad;
    u.heading_std_rad = kMaxHeadingStdRad;
  }

  status_.gyro_bias_rad_s = gyro_bias_rad_s_;
  status_.lever_arm_b_m = lever_arm_b_m_;
  status_.accel_bias_m_s2 = accel_bias_m_s2_;
  for (int i = 0; i < 3; ++i) {
    status_.gyro_bias_std_rad_s[i] = std::sqrt(P(S::kGyroBias + i, S::kGyroBias + i));
    status_.accel_bias_std_m_s2[i] = std::sqrt(P(S::kAccelBias + i, S::kAccelBias + i));
    status_.lever_arm_std_m[i] = std::sqrt(P(S::kLever + i, S::kLever + i));
  }
  update_navigation();
  follow_position();
  status_.gyro_noise_scale = std::max(1.0, gyro_nis_ewma_ / 3.0);
  status_.accel_noise_scale = std::max(1.0, accel_nis_ewma_ / 3.0);
}

bool FilterAligner::travelling() const noexcept {
  // The newest valid ping's word holds through a loss of bottom lock: a vehicle that was
  // moving is taken to move on until a ping says otherwise.
  return dvl_seen_ && dvl_mean_velocity_d_m_s_.norm() >
                          std::max(config_.aiding.still_speed_m_s, 3.0 * dvl_mean_sigma_m_s_);
}

void FilterAligner::aiding_updates(std::int64_t t_end_ns,
                                   const Eigen::Vector3d& gyro_mean) noexcept {
  // A ping from after the block (a replay of older steps, or a clock ahead) waits for its
  // block; one that is too old is dropped.
  const auto age_s = [t_end_ns](std::int64_t t_ns) {
    return static_cast<double>(t_end_ns - t_ns) / kNsPerS;
  };
  bool updated = false;
  if (have_pending_velocity_ && age_s(pending_velocity_.t_ns) >= -1e-3) {
    have_pending_velocity_ = false;
    if (age_s(pending_velocity_.t_ns) > config_.aiding.max_age_s) {
      ++navigation_.velocity.stale;
    } else {
      velocity_update(gyro_mean);
      updated = true;
    }
  }
  if (have_pending_depth_ && age_s(pending_depth_.t_ns) >= -1e-3) {
    have_pending_depth_ = false;
    if (age_s(pending_depth_.t_ns) > config_.aiding.max_age_s) {
      ++navigation_.depth.stale;
    } else {
      depth_update(age_s(pending_depth_.t_ns));
      updated = true;
    }
  }
  if (updated) {
    feed_back();
    if (in_static_mode_) nav_.v_n_m_s.setZero();
  }
}

void FilterAligner::velocity_update(const Eigen::Vector3d& gyro_mean) noexcept {
  // Predicted DVL velocity: R_db (C_bn v_n + omega_eb x l_dvl). With the invariant velocity
  // error w = v_est - C_nb_est C_bn v: C_bn_est v_est - C_bn v = C_bn_est w, so
  // z = predicted - measured = R_db C_bn_est w: no attitude term at all (a DVL cannot tell a
  // heading error; a Jacobian in phi taken at a poor velocity estimate would pretend it can).
  const VelocityMeasurement& m = pending_velocity_;
  const AidingConfig& a = config_.aiding;
  const Eigen::Matrix3d C_bn = nav_.q_nb.toRotationMatrix().transpose();
  const Eigen::Matrix3d R_db = a.dvl_R_bd.transpose();
  const Eigen::Vector3d omega_eb_b =
      gyro_mean - gyro_bias_rad_s_ - C_bn * earth_.omega_ie_n_rad_s();
  const Eigen::Vector3d predicted =
      R_db * (C_bn * nav_.v_n_m_s + omega_eb_b.cross(a.dvl_lever_arm_b_m));
  const Eigen::Vector3d z = predicted - m.velocity_d_m_s;
  Matrix3x15 H = Matrix3x15::Zero();
  H.block<3, 3>(0, S::kVel) = R_db * C_bn;
  // The scale uncertainty as noise keeps the gate honest; its effect on position is carried
  // separately (update_navigation).
  const double scale_m_s = a.dvl_scale_sigma * m.velocity_d_m_s.norm();
  Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
  R.diagonal() = m.sigma_m_s.cwiseAbs2().array() + scale_m_s * scale_m_s;
  if (kf_.update(z, H, R, kGate3Dof)) {
    ++navigation_.velocity.used;
    since_velocity_s_ = 0.0;
    rejected_in_a_row_ = 0;
    return;
  }
  ++navigation_.velocity.rejected;
  ++status_.rejected_updates;
  if (++rejected_in_a_row_ < kMaxRejectedPings) return;
  // The filter lost the velocity (unaided too long): restart it from this ping, its
  // covariance from the ping's noise plus a margin, decoupled from the rest.
  rejected_in_a_row_ = 0;
  nav_.v_n_m_s =
      C_bn.transpose() * (a.dvl_R_bd * m.velocity_d_m_s - omega_eb_b.cross(a.dvl_lever_arm_b_m));
  const double sigma = std::hypot(m.sigma_m_s.maxCoeff(), kVelocityRestartSigma_m_s);
  reset_group(kf_.covariance(), S::kVel, sigma);
  ++navigation_.velocity_restarts;
  since_velocity_s_ = 0.0;
}

void FilterAligner::depth_update(double age_s) noexcept {
  // Down position of the sensor (from the start) against the measured depth; the first
  // reading sets the reference. (C_est l)_D = (C l)_D + ([(C l) x] phi)_D.
  const DepthMeasurement& m = pending_depth_;
  const Eigen::Vector3d lever_n = nav_.q_nb.toRotationMatrix() * config_.aiding.depth_lever_arm_b_m;
  // Carried back to the reading's time with the down velocity (a dive at 0.5 m/s moves 5 cm
  // in a 0.1 s block).
  const double down_m = position_offset_n_m_.z() + nav_.p_n_m.z() + lever_n.z() -
                        nav_.v_n_m_s.z() * std::max(age_s, 0.0);
  if (!have_depth_reference_) {
    have_depth_reference_ = true;
    depth_reference_m_ = m.depth_m - down_m;
    // The reference carries the first reading's noise: the down position from the start is
    // known no better than that.
    depth_reference_var_m2_ = m.sigma_m * m.sigma_m;
    ++navigation_.depth.used;
    since_depth_s_ = 0.0;
    return;
  }
  const double z = down_m - (m.depth_m - depth_reference_m_);
  Eigen::Matrix<double, 1, S::kSize> h = Eigen::Matrix<double, 1, S::kSize>::Zero();
  h(0, S::kPos + 2) = 1.0;
  h.segment<3>(S::kPhi) = skew(lever_n).row(2);
  if (kf_.update(z, h, m.sigma_m * m.sigma_m, kGate1Dof)) {
    ++navigation_.depth.used;
    since_depth_s_ = 0.0;
  } else {
    ++navigation_.depth.rejected;
    ++status_.rejected_updates;
  }
}

void FilterAligner::update_navigation() noexcept {
  const StateMatrix& P = kf_.covariance();
  NavigationSolution& n = navigation_;
  n.t_ns = solution_.t_ns;
  n.valid = coarse_done_;
  n.velocity_aided = velocity_aided();
  n.depth_aided = since_depth_s_ < config_.aiding.dvl_timeout_s;
  n.velocity_n_m_s = nav_.v_n_m_s;
  n.velocity_cov_m2_s2 = velocity_error_covariance();
  n.position_n_m = position_offset_n_m_ + nav_.p_n_m;
  n.position_cov_m2 = P.block<3, 3>(S::kPos, S::kPos);
  n.position_cov_m2.diagonal().array() += position_offset_var_m2_;
  // A DVL scale error moves the position along the track by scale x distance, not as a random
  // walk: added horizontally.
  if (have_depth_reference_) n.position_cov_m2(2, 2) += depth_reference_var_m2_;
  const double along_m = config_.aiding.dvl_scale_sigma * n.distance_m;
  if (dvl_seen_) {
    n.position_cov_m2(0, 0) += along_m * along_m;
    n.position_cov_m2(1, 1) += along_m * along_m;
  }
}

void FilterAligner::follow_position() noexcept {
  if (!velocity_aided() || !navigation_.valid) return;
  // The moved position from the given one, over the WGS84 radii there (a first-order step is
  // enough: the model is refreshed every 100 m).
  const Eigen::Vector3d moved = navigation_.position_n_m - earth_given_at_n_m_;
  if (!moved.allFinite()) return;
  const double latitude_deg = std::clamp(
      earth_given_latitude_deg_ + moved.x() / earth_.meridian_radius_m() / kRadPerDeg, -90.0, 90.0);
  const double height_m = std::clamp(earth_given_height_m_ - moved.z(), -12000.0, 20000.0);
  constexpr double kRefreshLatitude_deg = 1e-3;  // about 110 m
  constexpr double kRefreshHeight_m = 10.0;
  if (std::abs(latitude_deg - earth_.latitude_deg()) < kRefreshLatitude_deg &&
      std::abs(height_m - earth_.height_m()) < kRefreshHeight_m) {
    return;
  }
  earth_ = EarthModel(latitude_deg, height_m);  // in range by the clamps: does not throw
}

bool FilterAligner::add_velocity(const VelocityMeasurement& v) noexcept {
  ++navigation_.velocity.received;
  if (!v.valid || !v.velocity_d_m_s.allFinite() || !v.sigma_m_s.allFinite() ||
      !(v.sigma_m_s.minCoeff() > 0.0)) {
    ++navigation_.velocity.invalid;
    return false;
  }
  if (have_pending_velocity_) ++navigation_.velocity.stale;
  pending_velocity_ = v;
  have_pending_velocity_ = true;
  // The mean ping velocity (outliers left out) decides whether the vehicle travels.
  const double sigma = v.sigma_m_s.maxCoeff();
  const double a =
      dvl_seen_
          ? std::clamp(static_cast<double>(v.t_ns - last_ping_t_ns_) / kNsPerS / kDvlMeanTau_s, 0.0,
                       1.0)
          : 1.0;
  const double deviation = (v.velocity_d_m_s - dvl_mean_velocity_d_m_s_).norm();
  if (!dvl_seen_ || deviation <= kDvlMeanOutlierSigma * sigma || ++dvl_mean_skipped_ >= 3) {
    dvl_mean_skipped_ = 0;
    dvl_mean_velocity_d_m_s_ += a * (v.velocity_d_m_s - dvl_mean_velocity_d_m_s_);
    // Noise of an exponential mean of white samples: sigma sqrt(a / (2 - a)).
    dvl_mean_sigma_m_s_ = sigma * std::sqrt(a / std::max(2.0 - a, 1.0));
  }
  last_ping_t_ns_ = v.t_ns;
  dvl_seen_ = true;
  return true;
}

bool FilterAligner::add_depth(const DepthMeasurement& d) noexcept {
  ++navigation_.depth.received;
  if (!d.valid || !std::isfinite(d.depth_m) || !std::isfinite(d.sigma_m) || !(d.sigma_m > 0.0)) {
    ++navigation_.depth.invalid;
    return false;
  }
  if (have_pending_depth_) ++navigation_.depth.stale;
  pending_depth_ = d;
  have_pending_depth_ = true;
  return true;
}

}  // namespace gyrocompass::estimator
