#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gyrocompass/estimator/alignment/alignment_state.hpp"
#include "gyrocompass/estimator/alignment/block_accumulator.hpp"
#include "gyrocompass/estimator/alignment/heading_uncertainty.hpp"
#include "gyrocompass/estimator/alignment/triad.hpp"
#include "gyrocompass/estimator/earth_model.hpp"
#include "gyrocompass/estimator/measurement.hpp"
#include "gyrocompass/estimator/noise_model.hpp"

namespace gyrocompass::estimator {

/// Configuration of StaticAligner; validated by its constructor.
struct AlignerConfig {
  /// Averaging time needed for ALIGNED, then a sliding window [s], [1, 3600].
  double window_s = 30.0;
  /// Block length for the motion check and the sliding window [s], [0.001, 60], <= window_s
  /// (the window holds whole blocks, so it cannot be shorter than one) and >= window_s / 360000
  /// (memory: the ring holds 2 * ceil(window_s / block_s) blocks of 64 bytes; 38 KB by default).
  double block_s = 0.1;
  /// A block whose mean differs from the window mean by more than motion_k_sigma times the
  /// noise-predicted sigma (or the floors below) counts as motion. [3, 100]
  double motion_k_sigma = 8.0;
  double motion_gyro_floor_rad_s = 2.0e-5;  ///< smallest gyro step called motion [rad/s], >= 0
  double motion_accel_floor_m_s2 = 5.0e-3;  ///< smallest accel step called motion [m/s^2], >= 0
  /// |mean accel| may differ from normal gravity by this fraction before FAULT (units, wrong
  /// sensor, free fall). (0, 1]
  double gravity_tolerance = 0.05;
  NoiseModel noise = NoiseModel::kvh1750();  ///< densities >= 0; they set the motion thresholds
  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();  ///< subtracted from every sample
  Eigen::Vector3d accel_bias_m_s2 = Eigen::Vector3d::Zero();  ///< subtracted from every sample
};

/// The aligner's current answer.
struct AlignmentSolution {
  AlignmentState state = AlignmentState::kWaiting;
  std::int64_t t_ns = 0;              ///< time of the last sample of the last closed block [ns]
  bool attitude_valid = false;        ///< attitude and uncertainty are meaningful
  Attitude attitude;                  ///< running estimate while COLLECTING, final when ALIGNED
  AttitudeUncertainty uncertainty;    ///< predicted from noise, averaging time and latitude
  double averaging_s = 0.0;           ///< samples * mean sample period [s] (gaps excluded)
  double progress = 0.0;              ///< averaging_s / window_s, [0, 1]
  std::uint64_t samples = 0;          ///< samples in the current average
  std::uint64_t samples_total = 0;    ///< samples seen since construction
  std::uint64_t invalid_samples = 0;  ///< samples dropped: invalid status bits or non-finite values
  std::uint32_t motion_restarts = 0;  ///< motion episodes (entries into kMotionDetected)
  /// Bias-corrected means of the window [rad/s], [m/s^2]. While the window is empty (after a
  /// fault or motion) they hold the last closed block's means, for diagnosis.
  Eigen::Vector3d gyro_mean_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_mean_m_s2 = Eigen::Vector3d::Zero();
  std::string fault_reason;  ///< set with kFault / kMotionDetected, else empty
};

/// Static north seeking (paper Eq. 1-3) with a running estimate, honest sigma and a motion check.
/// Samples are grouped in blocks of block_s; the average covers whole blocks of the last
/// window_s seconds. add() never throws and never allocates after construction.
///
/// Blocks: a block starts with a valid sample and closes as soon as it spans block_s (its last
/// sample plus one sample period reaches block_s), or when a sample arrives block_s or more after
/// its first one (a gap: the late sample starts the next block), or when time runs backwards.
/// Invalid samples (status bits, NaN/Inf values) are counted and otherwise ignored, timestamps
/// included. At each block close, in this order:
///  (a) gravity: | |block mean accel - bias| - g | > gravity_tolerance * g  -> kFault, window
///      cleared; the reason gives both magnitudes and suggests checking units.
///  (b) motion: with a non-empty window, any axis of the block's mean gyro (accel) differing from
///      the window mean by more than max(k * sigma, floor), sigma = ARW (VRW) *
///      sqrt(1/T_block + 1/T_window); with an empty window, | |block mean gyro - bias| - Omega_e |
///      > max(k * ARW / sqrt(T_block), gyro floor). Motion -> window cleared, kMotionDetected
///      (motion_restarts counts the episodes), the reason names sensor, axis and size.
///  (c) otherwise the block joins the sliding window: kCollecting, then kAligned once the window
///      is full (it spans window_s: ceil(window_s / block_s) blocks at a steady rate); from then
///      on the oldest blocks leave as new ones enter, keeping window_s. The ring has room for
///      twice that many blocks, as blocks can be shorter than block_s (gaps, bursty stamps);
///      should it fill up, the window counts as full too.
/// The next sane, still block after (a) or (b) starts a new window (kCollecting).
/// After every block close the solution is recomputed: TRIAD on the bias-corrected window means,
/// averaging_s = samples in the window * mean sample period, predicted uncertainty for
/// averaging_s, progress = min(1, averaging_s / window_s).
/// Timing: a block's sample period is the mean of its sample intervals shorter than block_s
/// (gaps do not count as averaging time; bursty arrival timestamps average out). Samples are
/// weighted equally within a block and blocks by their duration, so the window mean is a time
/// average and its variance is density^2 / averaging_s even across a change of sample rate.
class StaticAligner {
 public:
  /// @throws std::invalid_argument for out-of-range config values (names the field and range).
  StaticAligner(const AlignerConfig& config, const EarthModel& earth);

  /// Feeds one measurement; returns the state after it.
  AlignmentState add(const ImuMeasurement& m) noexcept;
  [[nodiscard]] const AlignmentSolution& solution() const noexcept { return solution_; }
  /// Drops the average and the open block and starts again (e.g. on a command): state kWaiting
  /// until the next valid sample. The counters (samples_total, invalid_samples,
  /// motion_restarts) are kept.
  void restart() noexcept;
  /// New position: gravity and the sigma model follow; the average is kept.
  void set_earth(const EarthModel& earth) noexcept;
  [[nodiscard]] const AlignerConfig& config() const noexcept { return config_; }
  [[nodiscard]] const EarthModel& earth() const noexcept { return earth_; }

 private:
  /// The sums of the block being filled (equal weights within a block, robust to timestamp
  /// jitter and bursts); its timing is in blocks_.
  struct Block {
    Eigen::Vector3d gyro_sum = Eigen::Vector3d::Zero();
    Eigen::Vector3d accel_sum = Eigen::Vector3d::Zero();
  };
  /// A closed block in the window: its means weighted by its duration (count * mean sample
  /// period), so that the window mean stays a time average when the sample rate changes.
  struct WindowBlock {
    Eigen::Vector3d gyro_integral = Eigen::Vector3d::Zero();   // mean * duration [rad]
    Eigen::Vector3d accel_integral = Eigen::Vector3d::Zero();  // mean * duration [m/s]
    std::uint64_t count = 0;
    double duration_s = 0.0;
  };
  void close_block() noexcept;
  /// Sets fault_reason and returns true when the block shows motion against the window.
  bool block_is_motion(const Eigen::Vector3d& gyro_mean, const Eigen::Vector3d& accel_mean,
                       double duration_s) noexcept;
  void update_solution() noexcept;
  void push_block(const WindowBlock& block) noexcept;
  void evict_oldest() noexcept;
  void clear_window() noexcept;
  void resum_window() noexcept;

  AlignerConfig config_;
  EarthModel earth_;
  std::vector<WindowBlock> ring_;  // closed blocks of the window; size() = capacity (2x nominal)
  std::size_t ring_head_ = 0;      // oldest block
  std::size_t ring_size_ = 0;
  Block current_;
  BlockAccumulator blocks_;  // the timing of current_ and the stream
  WindowBlock window_;       // sums over the ring
  AlignmentSolution solution_;
  bool window_full_ = false;  // sticky until the window is cleared
  std::size_t evictions_since_resum_ = 0;
};

}  // namespace gyrocompass::estimator
