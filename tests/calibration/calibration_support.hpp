#pragma once
// Test support: simulated calibration campaigns run straight into the static detector and the
// bias calibration (SimSampleSource: the simulator's numbers without the byte path).

#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <numbers>
#include <vector>

#include "gyrocompass/estimator/calibration/bias_calibration.hpp"
#include "gyrocompass/estimator/calibration/static_detector.hpp"
#include "gyrocompass/estimator/earth_model.hpp"
#include "gyrocompass/hal/imu_source.hpp"
#include "gyrocompass/hal/sim/sim_config.hpp"
#include "gyrocompass/hal/sim/sim_sample_source.hpp"
#include "gyrocompass/runtime/imu_measurement.hpp"

namespace gyrocompass::caltest {

inline constexpr double kDeg = std::numbers::pi / 180.0;
inline constexpr double kRadSPerDegH = kDeg / 3600.0;
inline constexpr double kM_S2PerMg = 9.80665e-3;  // the unit mg (standard gravity), not local g

using runtime::to_measurement;

/// Feeds every sample of `source` to `detector`, then finish().
inline void run_detector(hal::ImuSource& source, estimator::StaticDetector& detector) {
  hal::ImuSample sample;
  while (source.read(sample, std::chrono::milliseconds(1000)) == hal::ReadStatus::kSample) {
    detector.add(to_measurement(sample));
  }
  detector.finish();
}

/// Simulates `config` without the byte path and returns the detector after the whole stream.
inline estimator::StaticDetector detect(
    const hal::sim::SimConfig& config,
    const estimator::StaticDetectorConfig& detector_config = {}) {
  hal::sim::SimSampleSource source(config);
  estimator::StaticDetector detector(detector_config,
                                     estimator::EarthModel(config.lat_deg, config.height_m));
  run_detector(source, detector);
  return detector;
}

/// The scenario: 12 poses, 60 s each, 5 s turns, gyro bias about 1 deg/h and accel
/// bias about 2 mg per axis (signs and sizes differ per axis), at 49 deg N.
inline hal::sim::SimConfig twelve_pose_campaign(std::uint64_t seed) {
  hal::sim::SimConfig config;
  config.lat_deg = 49.0;
  config.poses = hal::sim::calibration_poses_12(60.0, 5.0);
  config.gyro_bias_deg_h = {1.0, -0.8, 1.2};
  config.accel_bias_mg = {2.0, -1.5, 2.5};
  config.seed = seed;
  return config;
}

}  // namespace gyrocompass::caltest
