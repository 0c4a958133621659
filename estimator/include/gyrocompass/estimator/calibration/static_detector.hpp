#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gyrocompass/estimator/alignment/block_accumulator.hpp"
#include "gyrocompass/estimator/alignment/static_aligner.hpp"
#include "gyrocompass/estimator/calibration/static_pose.hpp"
#include "gyrocompass/estimator/earth_model.hpp"
#include "gyrocompass/estimator/noise_model.hpp"

namespace gyrocompass::estimator {

/// Configuration of StaticDetector; validated by its constructor. The thresholds follow from
/// the white-noise densities (in the spirit of Tedaldi et al., ICRA 2014, who threshold a
/// windowed variance against the variance of a still interval).
struct StaticDetectorConfig {
  double block_s = 1.0;  ///< analysis block [s], [0.01, 10]
  double min_pose_s =
      10.0;             ///< shortest still interval kept as a pose, after trimming [s], [1, 1e5]
  double trim_s = 1.0;  ///< dropped at both ends of every still interval [s], [0, 60]; rounded up
                        ///< to whole blocks (the hand leaving or touching the IMU)
  /// A block is still when every axis's sample variance is below variance_factor times the
  /// white-noise variance density^2 * rate (rate measured from the time stamps), so
  /// variance_factor^0.5 is how much noisier than the model the data may be. [1.2, 1e4]
  double variance_factor = 4.0;
  /// Splits a still run when a block mean differs from the run mean by more than
  /// max(k * density * sqrt(1/T_block + 1/T_run), floor) on any axis (a slow re-orientation or
  /// a bump too gentle for the variance test). [3, 100]
  double mean_k_sigma = 8.0;
  double step_gyro_floor_rad_s = 2.0e-5;  ///< smallest gyro step that splits a run [rad/s], >= 0
  double step_accel_floor_m_s2 = 5.0e-3;  ///< smallest accel step that splits a run [m/s^2], >= 0
  /// A still IMU reads the earth rate plus its bias: a block whose | |mean gyro| - Omega_e |
  /// exceeds this (plus mean_k_sigma * ARW / sqrt(T_block)) is turning. [rad/s], [0, 0.1];
  /// default 1e-4 rad/s = 20.6 deg/h, above any FOG bias, far below a hand-turned rate.
  double max_gyro_bias_rad_s = 1.0e-4;
  double gravity_tolerance = 0.05;  ///< | |mean accel| - g | / g allowed in a still block, (0, 1]
  NoiseModel noise = NoiseModel::kvh1750();  ///< densities > 0
};

/// What one stretch of the recording was classified as.
enum class IntervalKind : std::uint8_t {
  kPose,      ///< accepted static pose (see StaticDetector::poses())
  kTooShort,  ///< still, but shorter than min_pose_s after trimming
  kMotion,    ///< not still: variance, turning rate or a gravity magnitude off
  kGap,       ///< a hole in the time stamps longer than block_s
};
[[nodiscard]] const char* to_string(IntervalKind kind) noexcept;

/// A stretch of the recording with its classification, in time order.
struct DetectorInterval {
  IntervalKind kind = IntervalKind::kMotion;
  double t_start_s = 0.0;  ///< device time [s]
  double t_end_s = 0.0;    ///< device time [s]
  std::size_t pose = 0;    ///< index into poses() for kPose
  std::string reason;      ///< why it is not a pose (empty for kPose)
};

/// Segments a recording into static poses, streaming, sample by sample.
///
/// Samples are grouped in blocks of block_s (device time). A block is still when
///  (1) every gyro and accelerometer axis's sample variance is below
///      variance_factor * density^2 * rate,
///  (2) | |mean gyro| - Omega_e | <= max_gyro_bias_rad_s + mean_k_sigma * ARW / sqrt(T_block)
///      (catches a steady turn, whose rate has no variance), and
///  (3) | |mean accel| - g | <= gravity_tolerance * g.
/// Consecutive still blocks form a run; a still block whose mean steps away from the run mean
/// (mean_k_sigma, floors) ends the run and starts the next. A run ends at a non-still block, a
/// time gap or finish(); trim_s is cut from both ends and what remains becomes a pose when it
/// lasts min_pose_s, else a kTooShort interval. Invalid samples (status bits, NaN) are skipped.
/// Memory: the blocks of the current run (about 100 bytes per block_s) and the results.
class StaticDetector {
 public:
  /// @throws std::invalid_argument naming the field and its range.
  StaticDetector(const StaticDetectorConfig& config, const EarthModel& earth);

  /// Feeds one sample (time stamps non-decreasing; a backward step ends the block and run).
  void add(const ImuMeasurement& m) noexcept;
  /// Closes the last block and run. Further add() calls continue the stream.
  void finish() noexcept;

  /// Accepted poses, in time order.
  [[nodiscard]] const std::vector<StaticPose>& poses() const noexcept { return poses_; }
  /// Every classified stretch (poses, short still intervals, motion, gaps), in time order.
  [[nodiscard]] const std::vector<DetectorInterval>& intervals() const noexcept {
    return intervals_;
  }
  /// One line per reason poses were not found, e.g. "3 still intervals shorter than 10 s
  /// (at 12.0 s for 6.0 s, ...)", "12 motion intervals (62.0 s in all): gyro variance up to
  /// 3e+06x the noise model, ...". Empty when nothing was rejected.
  [[nodiscard]] std::vector<std::string> rejection_summary() const;

  /// Length of the still run still open (not yet a pose or rejected) [s], untrimmed; 0 while
  /// the IMU moves. A live campaign uses it to tell the operator how long to keep holding.
  [[nodiscard]] double open_still_s() const noexcept { return run_duration_s_; }
  [[nodiscard]] std::uint64_t samples() const noexcept { return samples_; }
  [[nodiscard]] std::uint64_t invalid_samples() const noexcept { return invalid_samples_; }
  /// Median over still blocks of (sample variance / model variance), per sensor: how much
  /// noisier the data is than the noise model (1 = as modelled). 0 before any still block.
  [[nodiscard]] double gyro_variance_ratio() const noexcept;
  [[nodiscard]] double accel_variance_ratio() const noexcept;
  [[nodiscard]] const StaticDetectorConfig& config() const noexcept { return config_; }

 private:
  struct Block {
    Eigen::Vector3d gyro_mean = Eigen::Vector3d::Zero();
    Eigen::Vector3d accel_mean = Eigen::Vector3d::Zero();
    std::uint64_t count = 0;
    std::int64_t t_first_ns = 0;
    std::int64_t t_last_ns = 0;
    double duration_s = 0.0;  // count * mean sample period
  };
  struct Accumulator {
    Eigen::Vector3d gyro_ref = Eigen::Vector3d::Zero();  // first sample: shifted sums
    Eigen::Vector3d accel_ref = Eigen::Vector3d::Zero();
    Eigen::Vector3d gyro_sum = Eigen::Vector3d::Zero();
    Eigen::Vector3d accel_sum = Eigen::Vector3d::Zero();
    Eigen::Vector3d gyro_sq = Eigen::Vector3d::Zero();
    Eigen::Vector3d accel_sq = Eigen::Vector3d::Zero();
  };

  void close_block() noexcept;
  void end_run() noexcept;
  void note_motion(double t_start_s, double t_end_s, const std::string& reason, double severity);

  StaticDetectorConfig config_;
  EarthModel earth_;
  std::size_t trim_blocks_ = 0;
  Accumulator acc_;          // the sums of the open block
  BlockAccumulator blocks_;  // its timing, shared with StaticAligner
  std::vector<Block> run_;
  Eigen::Vector3d run_gyro_sum_ = Eigen::Vector3d::Zero();  // sum of mean * duration
  Eigen::Vector3d run_accel_sum_ = Eigen::Vector3d::Zero();
  double run_duration_s_ = 0.0;
  std::vector<StaticPose> poses_;
  std::vector<DetectorInterval> intervals_;
  std::vector<float> gyro_ratios_;  // per still block: max-axis variance / model variance
  std::vector<float> accel_ratios_;
  std::uint64_t samples_ = 0;
  std::uint64_t invalid_samples_ = 0;
  // The open motion interval (merged across consecutive non-still blocks).
  bool in_motion_ = false;
  double motion_start_s_ = 0.0;
  double motion_end_s_ = 0.0;
  double motion_worst_ratio_ = 0.0;
  std::string motion_reason_;
};

}  // namespace gyrocompass::estimator
