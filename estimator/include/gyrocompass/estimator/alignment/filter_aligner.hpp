#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gyrocompass/estimator/aiding.hpp"
#include "gyrocompass/estimator/alignment/error_state_filter.hpp"
#include "gyrocompass/estimator/alignment/inertial_coarse.hpp"
#include "gyrocompass/estimator/alignment/static_aligner.hpp"
#include "gyrocompass/estimator/alignment/strapdown.hpp"
#include "gyrocompass/estimator/earth_model.hpp"
#include "gyrocompass/estimator/noise_model.hpp"

namespace gyrocompass::estimator {

/// Configuration of FilterAligner; validated by its constructor (each field names its range).
struct FilterConfig {
  /// Data needed before ALIGNED [s], [1, 3600] (the same meaning as AlignerConfig::window_s).
  double window_s = 30.0;
  /// Strapdown step [s], [0.0005, 0.05]: samples are compounded (coning, sculling) into steps.
  double step_s = 0.01;
  /// Filter block [s], [0.02, 1], >= step_s: still test, static updates, covariance steps.
  double block_s = 0.1;
  /// Coarse alignment on a still base (TRIAD of the first still seconds) [s], [1, 600].
  double coarse_still_s = 5.0;
  /// Coarse alignment on a moving base (inertial-frame fit) [s], [5, 600], >= coarse_still_s.
  double coarse_moving_s = 30.0;
  /// Still test: a block is still when its mean gyro is within k sigma of earth rate + bias and
  /// its mean accel within k sigma of the previous block's. [3, 100]
  double still_k_sigma = 6.0;
  double still_gyro_floor_rad_s = 2.0e-5;  ///< smallest gyro deviation called motion, >= 0
  double still_accel_floor_m_s2 = 5.0e-3;  ///< smallest accel step called motion, >= 0
  /// Body rate above which the base is maneuvering (a turn or a tilt change): position aiding
  /// pauses until it has been below for maneuver_settle_s. [rad/s], (0, 1]
  double maneuver_rate_rad_s = 0.05;
  double maneuver_settle_s = 2.0;  ///< [s], [0, 60]
  /// Interval of the position-hold updates while the base sways [s], [0.1, 10].
  double position_interval_s = 1.0;
  /// Smallest position-hold sigma [m], (0, 100]; the filter raises it to what the residuals show.
  double position_floor_m = 0.01;
  /// A base that holds a place comes out of a turn with about no velocity. Faster than this
  /// (and beyond 3 sigma) after a maneuver, with no DVL, it travels: no position hold, free
  /// inertial until still again (BaseMotion::kTravelling). [m/s], (0, 10]
  double position_hold_max_speed_m_s = 0.2;
  /// A gap between samples longer than this restarts the alignment [s], (0, 10].
  double max_gap_s = 0.1;
  /// |mean accel| (1 s average) may differ from normal gravity by this fraction. (0, 1]
  double gravity_tolerance = 0.05;
  /// Sensor noise: the prior; residuals larger than it raise the filter's noise. Densities > 0.
  NoiseModel noise = NoiseModel::kvh1750();
  /// 1-sigma prior of the gyro bias left after calibration [rad/s], >= 0 (per axis).
  double gyro_bias_prior_rad_s = 2.4240684e-7;  // 0.05 deg/h
  /// 1-sigma prior of the accelerometer bias left [m/s^2], >= 0 (per axis).
  double accel_bias_prior_m_s2 = 4.903325e-3;  // 0.5 mg
  /// Bias random walks [rad/s/sqrt(s)], [m/s^2/sqrt(s)], >= 0.
  double gyro_bias_walk_rad_s_sqrt_s = 4.0e-9;
  double accel_bias_walk_m_s2_sqrt_s = 1.0e-6;
  /// Lever arm from the base's centre of rotation to the IMU, body axes [m], and its 1-sigma
  /// uncertainty per axis [m], [0, 100]. With a sigma > 0 the filter estimates the lever arm
  /// from the sway; that couples with heading (bilinear) and, in the Monte Carlo of
  /// docs/accuracy.md, made the heading overconfident, so the default takes the configured
  /// value as known and lets the position-hold sigma absorb what it does not explain.
  Eigen::Vector3d lever_arm_b_m = Eigen::Vector3d::Zero();
  double lever_arm_prior_m = 2.0;
  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();  ///< calibration, subtracted
  Eigen::Vector3d accel_bias_m_s2 = Eigen::Vector3d::Zero();  ///< calibration, subtracted
  /// DVL and depth sensor mounting and trust (add_velocity, add_depth).
  AidingConfig aiding;
};

/// What the base is doing, as the filter sees it.
enum class BaseMotion : std::uint8_t {
  kUnknown = 0,      ///< no block yet
  kStill = 1,        ///< still: earth-rate and gravity updates (the gyrocompass proper)
  kSwaying = 2,      ///< moving about a fixed place: strapdown with position-hold updates
  kManeuvering = 3,  ///< turning or tilting: strapdown only, no aiding
  /// Moving away from its place with no DVL: the position hold's residuals grew beyond any sway
  /// (travel); strapdown only, no aiding, until the base is still again or a DVL aids.
  kTravelling = 4,
};
[[nodiscard]] const char* to_string(BaseMotion motion) noexcept;

/// The filter's view beyond AlignmentSolution: biases, motion, counters.
struct FilterStatus {
  BaseMotion motion = BaseMotion::kUnknown;
  bool coarse_done = false;
  bool coarse_from_still = false;  ///< TRIAD (true) or the inertial-frame fit (false)
  /// Total gyro / accel bias estimates (calibration + filter) [rad/s], [m/s^2], and 1-sigma.
  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_std_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_m_s2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_std_m_s2 = Eigen::Vector3d::Zero();
  double still_s = 0.0;            ///< time spent still since the (re)start [s]
  double moving_s = 0.0;           ///< time spent swaying or maneuvering [s]
  double gyro_noise_scale = 1.0;   ///< residual / prior noise of the still gyro updates (>= 1)
  double accel_noise_scale = 1.0;  ///< the same for the accelerometers
  Eigen::Vector3d position_sigma_m = Eigen::Vector3d::Zero();  ///< position-hold sigma in use
  Eigen::Vector3d lever_arm_b_m = Eigen::Vector3d::Zero();     ///< lever arm estimate [m]
  Eigen::Vector3d lever_arm_std_m = Eigen::Vector3d::Zero();
  std::uint64_t rejected_updates = 0;  ///< updates refused by the chi-square gate
  std::uint32_t restarts = 0;          ///< data gaps or faults that restarted the alignment
  /// Times the position hold was given up because the base travelled (BaseMotion::kTravelling).
  std::uint32_t travel_detections = 0;
  std::uint32_t relinearizations = 0;  ///< re-runs over the first data from a better start
};

/// North seeking on a still or moving base (alignment.method: filter).
///
/// 1. Coarse: the first coarse_still_s of a still base give TRIAD; otherwise coarse_moving_s of
///    data give the inertial-frame fit (InertialCoarseAligner), which angular motion does not
///    disturb. Steps are kept meanwhile and replayed through the filter from the first one, so
///    no data is lost to the coarse stage. Until 60 s of data, every 10 s, the filter is run
///    again over the kept steps from the start attitude its estimate implies (an iterated
///    filter: a coarse heading error of many degrees no longer leaves linearisation error).
/// 2. Fine: an 18-state error-state Kalman filter (ErrorState) on a strapdown navigator at a
///    fixed place. Each block is classified: still blocks (mean gyro within k sigma of earth
///    rate + bias, mean accel steady) hold the attitude and update with the earth-rate (gyro)
///    and gravity (accel) residuals; moving blocks are mechanized and, unless the base is
///    maneuvering, the position of the centre of rotation (IMU position minus C_nb times the
///    lever arm, which the filter estimates) is held to its anchor, with a sigma that follows
///    the residuals (heave, drift). A turn between still periods is tracked by the gyros and the
///    covariance, which makes the horizontal gyro biases observable (two-/four-position,
///    maytag north finding).
/// add() never throws and does not allocate after construction.
class FilterAligner {
 public:
  /// @throws std::invalid_argument for out-of-range config values (names the field and range).
  FilterAligner(const FilterConfig& config, const EarthModel& earth);

  /// Feeds one measurement; returns the state after it.
  AlignmentState add(const ImuMeasurement& m) noexcept;
  [[nodiscard]] const AlignmentSolution& solution() const noexcept { return solution_; }
  [[nodiscard]] const FilterStatus& status() const noexcept { return status_; }
  /// Starts again (a command): state kWaiting until the next valid sample; counters kept.
  void restart() noexcept;
  /// New position: gravity and earth rate follow; the estimate is kept. While DVL-aided the
  /// filter then moves its earth model with the dead-reckoned position itself (latitude from
  /// the north displacement, height from the down one), so a long run north keeps the earth
  /// rate and gravity of where the vehicle is.
  void set_earth(const EarthModel& earth) noexcept;
  [[nodiscard]] const FilterConfig& config() const noexcept { return config_; }
  [[nodiscard]] const EarthModel& earth() const noexcept { return earth_; }
  /// Queues a DVL ping for the block being filled (the newest ping wins). Returns false, and
  /// counts it, when it is flagged invalid, not finite or its sigma is not > 0. noexcept.
  bool add_velocity(const VelocityMeasurement& v) noexcept;
  /// Queues a depth reading likewise.
  bool add_depth(const DepthMeasurement& d) noexcept;
  /// Velocity and dead-reckoned position (valid once the fine filter runs).
  [[nodiscard]] const NavigationSolution& navigation() const noexcept { return navigation_; }
  /// Error-state covariance (for tests and diagnostics).
  [[nodiscard]] const StateMatrix& covariance() const noexcept { return kf_.covariance(); }

 private:
  void restart_after(const char* reason, std::int64_t t_ns) noexcept;
  void integrate(const ImuMeasurement& m, double dt) noexcept;
  void take_step() noexcept;
  void coarse_step(const StepIncrement& step) noexcept;
  bool try_coarse() noexcept;
  void start_fine(const Eigen::Matrix3d& C0, bool keep_noise_scale = false) noexcept;
  /// The fine filter's bookkeeping and the estimates back to their configured start.
  void reset_fine_state() noexcept;
  void relinearize() noexcept;
  void fine_step(const StepIncrement& step) noexcept;
  void process_block() noexcept;
  void static_block(const Eigen::Vector3d& gyro_mean, const Eigen::Vector3d& accel_mean,
                    double T) noexcept;
  void moving_block(double T, bool maneuvering) noexcept;
  void position_update() noexcept;
  /// After a maneuver: the filter's speed says the base travels (position_hold_max_speed_m_s).
  [[nodiscard]] bool moving_after_maneuver() const noexcept;
  /// Covariance of the NED velocity estimate's error v_est - v [m^2/s^2].
  [[nodiscard]] Eigen::Matrix3d velocity_error_covariance() const noexcept;
  /// The queued DVL ping and depth reading, if the block that just closed can use them.
  void aiding_updates(std::int64_t t_end_ns, const Eigen::Vector3d& gyro_mean) noexcept;
  void velocity_update(const Eigen::Vector3d& gyro_mean) noexcept;
  void depth_update(double age_s) noexcept;
  [[nodiscard]] bool velocity_aided() const noexcept {
    return since_velocity_s_ < config_.aiding.dvl_timeout_s;
  }
  /// The newest valid ping says the vehicle travels: no still blocks, no position hold.
  [[nodiscard]] bool travelling() const noexcept;
  void update_navigation() noexcept;
  /// Moves earth_ with the dead-reckoned position (DVL-aided only).
  void follow_position() noexcept;
  void feed_back() noexcept;
  /// The IMU's position now becomes the anchor (position 0, error sigma_m).
  void anchor_position(double sigma_m) noexcept;
  void update_solution() noexcept;
  /// Checks |mean accel| against normal gravity over 1 s; false (after a restart) if off.
  bool gravity_ok(const Eigen::Vector3d& accel_sum_m_s, double T, std::int64_t t_ns) noexcept;
  [[nodiscard]] bool block_is_still(const Eigen::Vector3d& gyro_mean,
                                    const Eigen::Vector3d& accel_mean, double T) const noexcept;

  FilterConfig config_;
  EarthModel earth_;
  // Where the earth model was last given (set_earth or construction), and the navigation
  // position then (NED from the start) [m]: the dead-reckoned position moves the model.
  double earth_given_latitude_deg_ = 0.0;
  double earth_given_height_m_ = 0.0;
  Eigen::Vector3d earth_given_at_n_m_ = Eigen::Vector3d::Zero();
  StepAccumulator accumulator_;
  InertialCoarseAligner coarse_;
  ErrorStateFilter kf_;
  StrapdownState nav_;
  Eigen::Vector3d gyro_bias_rad_s_ = Eigen::Vector3d::Zero();      // total estimate
  Eigen::Vector3d accel_bias_m_s2_ = Eigen::Vector3d::Zero();      // total estimate
  Eigen::Vector3d lever_arm_b_m_ = Eigen::Vector3d::Zero();        // estimate
  Eigen::Matrix3d anchor_attitude_ = Eigen::Matrix3d::Identity();  // attitude at the anchor
  // Sum of the heading corrections fed back since the fine filter (re)started [rad]: the
  // accelerometer-bias Jacobians use the attitude without them (bias_jacobian_attitude()).
  double heading_feedback_rad_ = 0.0;
  bool lever_released_ = false;  // the lever arm states are estimated
  [[nodiscard]] Eigen::Matrix3d bias_jacobian_attitude(const Eigen::Matrix3d& C_nb) const noexcept;

  // Coarse stage: the steps so far (replayed into the filter) and whether all were still.
  std::vector<StepIncrement> replay_;
  std::size_t replay_capacity_ = 0;
  bool coarse_done_ = false;
  double coarse_heading_sigma_rad_ = 0.0;
  double next_relinearize_s_ = 0.0;  // 0: the kept steps are gone
  bool replaying_ = false;
  bool coarse_all_still_ = true;
  Eigen::Vector3d coarse_gyro_sum_rad_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d coarse_accel_sum_m_s_ = Eigen::Vector3d::Zero();
  double coarse_block_t_s_ = 0.0;
  Eigen::Vector3d coarse_block_gyro_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d coarse_block_accel_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d coarse_prev_accel_mean_ = Eigen::Vector3d::Zero();
  bool coarse_have_prev_ = false;

  // Fine stage: the block being filled.
  std::vector<StepIncrement> block_;
  double block_t_s_ = 0.0;
  bool prev_block_still_ = false;
  bool in_static_mode_ = false;
  Eigen::Vector3d prev_accel_mean_ = Eigen::Vector3d::Zero();
  bool have_prev_accel_ = false;
  double since_maneuver_s_ = 1e9;
  bool anchored_ = false;
  bool holding_place_ = true;  // false once the position hold saw the base travel
  std::uint32_t position_rejected_in_a_row_ = 0;
  double since_position_update_s_ = 0.0;
  Eigen::Vector3d pos_z2_ = Eigen::Vector3d::Zero();  // EWMA of position residual^2
  double gyro_nis_ewma_ = 3.0;
  double accel_nis_ewma_ = 3.0;
  double noise_updates_ = 0.0;  // still-block updates in the noise-scale averages so far
  double gravity_check_s_ = 0.0;
  bool gravity_fault_ = false;
  Eigen::Vector3d gravity_check_sum_ = Eigen::Vector3d::Zero();

  // Time line.
  bool have_last_sample_ = false;
  bool have_pending_first_ = false;
  ImuMeasurement first_;
  std::int64_t last_t_ns_ = 0;
  std::uint32_t samples_per_step_ = 1;
  double elapsed_s_ = 0.0;  // data time since the (re)start [s]

  // Aiding: the newest ping / reading waiting for the next block, and the navigation output.
  VelocityMeasurement pending_velocity_;
  bool have_pending_velocity_ = false;
  DepthMeasurement pending_depth_;
  bool have_pending_depth_ = false;
  double since_velocity_s_ = 1e9;  // data time since a ping was used [s]
  double since_depth_s_ = 1e9;
  Eigen::Vector3d dvl_mean_velocity_d_m_s_ = Eigen::Vector3d::Zero();  // mean of the pings
  double dvl_mean_sigma_m_s_ = 0.0;                                    // its noise [m/s]
  std::uint32_t dvl_mean_skipped_ = 0;  // pings in a row left out of the mean
  std::int64_t last_ping_t_ns_ = 0;
  bool dvl_seen_ = false;  // a valid ping was received since the (re)start
  std::uint32_t rejected_in_a_row_ = 0;
  bool have_depth_reference_ = false;
  double depth_reference_m_ = 0.0;       // depth - down position at the first reading [m]
  double depth_reference_var_m2_ = 0.0;  // its variance (the first reading's noise) [m^2]
  Eigen::Vector3d position_offset_n_m_ = Eigen::Vector3d::Zero();  // start -> current anchor
  double position_offset_var_m2_ = 0.0;
  NavigationSolution navigation_;

  AlignmentSolution solution_;
  FilterStatus status_;
};

}  // namespace gyrocompass::estimator
