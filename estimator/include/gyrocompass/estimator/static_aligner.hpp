#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "gyrocompass/estimator/earth_model.hpp"
#include "gyrocompass/estimator/heading_uncertainty.hpp"
#include "gyrocompass/estimator/noise_model.hpp"
#include "gyrocompass/estimator/triad.hpp"

namespace gyrocompass::estimator {

/// One measurement handed to the estimator (body frame = IMU case axes).
struct ImuMeasurement {
  std::int64_t t_ns = 0;                                 ///< device time [ns]
  Eigen::Vector3d gyro_rad_s = Eigen::Vector3d::Zero();  ///< angular rate [rad/s]
  Eigen::Vector3d accel_m_s2 = Eigen::Vector3d::Zero();  ///< specific force [m/s^2]
  bool valid = true;                                     ///< all device status bits set
};

/// Alignment state, as published on the Heading topic.
enum class AlignmentState : std::uint8_t {
  kWaiting = 0,         ///< no data yet
  kCollecting = 1,      ///< averaging; the solution is a running estimate
  kAligned = 2,         ///< the averaging window is full; heading is valid
  kMotionDetected = 3,  ///< the IMU moved; the window restarted
  kFault = 4,           ///< data unusable (see fault_reason)
};

[[nodiscard]] const char* to_string(AlignmentState state) noexcept;

struct AlignerConfig {
  double window_s = 30.0;  ///< averaging time needed for ALIGNED, then a sliding window [s], [1, 3600]
  double block_s = 0.1;    ///< block length for the motion check and the sliding window [s]
  /// A block whose mean differs from the window mean by more than motion_k_sigma times the
  /// noise-predicted sigma (or the floors below) counts as motion. [3, 100]
  double motion_k_sigma = 8.0;
  double motion_gyro_floor_rad_s = 2.0e-5;   ///< smallest gyro step called motion [rad/s]
  double motion_accel_floor_m_s2 = 5.0e-3;   ///< smallest accel step called motion [m/s^2]
  /// |mean accel| may differ from normal gravity by this fraction before FAULT (units, wrong
  /// sensor, free fall). (0, 1]
  double gravity_tolerance = 0.05;
  NoiseModel noise = NoiseModel::kvh1750();
  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();   ///< subtracted from every sample
  Eigen::Vector3d accel_bias_m_s2 = Eigen::Vector3d::Zero();   ///< subtracted from every sample
};

/// The aligner's current answer.
struct AlignmentSolution {
  AlignmentState state = AlignmentState::kWaiting;
  std::int64_t t_ns = 0;             ///< time of the last sample used [ns]
  bool attitude_valid = false;       ///< attitude and uncertainty are meaningful
  Attitude attitude;                 ///< running estimate while COLLECTING, final when ALIGNED
  AttitudeUncertainty uncertainty;   ///< predicted from noise, averaging time and latitude
  double averaging_s = 0.0;          ///< time span averaged [s]
  double progress = 0.0;             ///< averaging_s / window_s, [0, 1]
  std::uint64_t samples = 0;         ///< samples in the current average
  std::uint64_t samples_total = 0;   ///< samples seen since construction
  std::uint64_t invalid_samples = 0; ///< samples dropped for invalid status bits
  std::uint32_t motion_restarts = 0; ///< times motion restarted the window
  Eigen::Vector3d gyro_mean_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_mean_m_s2 = Eigen::Vector3d::Zero();
  std::string fault_reason;          ///< set with kFault / kMotionDetected
};

/// Static north seeking (paper Eq. 1-3) with a running estimate, honest sigma and a motion check.
/// Samples are grouped in blocks of block_s; the average covers whole blocks of the last
/// window_s seconds. add() never throws and never allocates after construction.
class StaticAligner {
 public:
  /// @throws std::invalid_argument for out-of-range config values (names the field and range).
  StaticAligner(const AlignerConfig& config, const EarthModel& earth);

  /// Feeds one measurement; returns the state after it.
  AlignmentState add(const ImuMeasurement& m) noexcept;
  [[nodiscard]] const AlignmentSolution& solution() const noexcept { return solution_; }
  /// Drops the average and starts again (e.g. on a command).
  void restart() noexcept;
  /// New position: gravity and the sigma model follow; the average is kept.
  void set_earth(const EarthModel& earth) noexcept;
  [[nodiscard]] const AlignerConfig& config() const noexcept { return config_; }
  [[nodiscard]] const EarthModel& earth() const noexcept { return earth_; }

 private:
  struct Block {
    Eigen::Vector3d gyro_sum = Eigen::Vector3d::Zero();
    Eigen::Vector3d accel_sum = Eigen::Vector3d::Zero();
    std::uint64_t count = 0;
    std::int64_t t_first_ns = 0;
    std::int64_t t_last_ns = 0;
  };
  void close_block() noexcept;
  bool block_is_motion(const Block& block) const noexcept;
  void update_solution() noexcept;

  AlignerConfig config_;
  EarthModel earth_;
  std::vector<Block> ring_;  // completed blocks of the sliding window
  std::size_t ring_head_ = 0;
  std::size_t ring_size_ = 0;
  Block current_;
  Block window_;             // sums over the ring
  std::int64_t block_len_ns_ = 0;
  AlignmentSolution solution_;
};

}  // namespace gyrocompass::estimator
