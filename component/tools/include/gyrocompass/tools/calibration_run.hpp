#pragma once

#include <atomic>
#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gyrocompass/estimator/calibration/bias_calibration.hpp"
#include "gyrocompass/estimator/calibration/static_detector.hpp"
#include "gyrocompass/hal/imu_source.hpp"
#include "gyrocompass/hal/source_health.hpp"

namespace gyrocompass::tools {

/// Settings of one calibration run (`gyrocompass calibrate`).
struct CalibrationRunOptions {
  double latitude_deg = 49.0;  ///< geodetic latitude [deg], [-89, 89]
  double height_m = 0.0;       ///< [m]
  estimator::StaticDetectorConfig detector;
  estimator::CalibrationOptions calibration;
  const std::atomic<bool>* stop = nullptr;
};

/// Everything a calibration run found.
struct CalibrationRun {
  std::string source_description;
  hal::SourceHealth source_health;
  double latitude_deg = 0.0;
  double height_m = 0.0;
  std::uint64_t samples = 0;
  std::uint64_t invalid_samples = 0;
  double rate_hz = 0.0;     ///< measured from the device time stamps
  double duration_s = 0.0;  ///< of the recording
  bool stopped = false;
  std::vector<estimator::StaticPose> poses;
  std::vector<estimator::DetectorInterval> intervals;
  std::vector<std::string> rejections;  ///< StaticDetector::rejection_summary()
  double gyro_variance_ratio = 0.0;
  double accel_variance_ratio = 0.0;
  estimator::CalibrationResult result;  ///< result.ok false: result.reason says why
  /// result.reason plus, when too few poses were found, why the other intervals were rejected.
  [[nodiscard]] std::string refusal() const;
};

/// Reads `source` to its end through the static detector, then calibrates the poses.
/// @throws std::runtime_error for a source that delivers nothing (see read_all()),
///         std::invalid_argument for options out of range.
[[nodiscard]] CalibrationRun run_calibration(hal::ImuSource& source,
                                             const CalibrationRunOptions& options);

/// Human-readable report: poses (start, duration, residuals, weights), rejections, biases with
/// sigmas in deg/h and mg as well as SI, residual RMS, chi2, condition numbers, measured noise.
[[nodiscard]] std::string calibration_text(const CalibrationRun& run);

/// One JSON object: ok, reason, method, accel_model, accel_bias_m_s2 [3], gyro_bias_rad_s [3],
/// accel_bias_std_m_s2 [3], gyro_bias_std_rad_s [3], accel_matrix [3][3], poses [{index,
/// t_start_s, duration_s, samples, gyro_mean_rad_s, accel_mean_m_s2, residuals, weights}],
/// pose_count, poses_needed, accel_residual_rms_m_s2, gyro_residual_rms_rad_s, chi2, condition
/// numbers, noise, rejected intervals, source, samples, latitude_deg, height_m.
[[nodiscard]] nlohmann::json calibration_json(const CalibrationRun& run);

}  // namespace gyrocompass::tools
