#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "gyrocompass/config/config.hpp"
#include "gyrocompass/estimator/calibration/bias_calibration.hpp"

namespace gyrocompass::tools {

/// A sensor calibration as `gyrocompass calibrate` writes it and `align`/`run` read it
/// (`--calibration FILE`). Body frame = IMU case axes; SI units; the YAML keys are the field
/// names below under a top-level `calibration:` map (docs/calibration.md).
struct CalibrationFile {
  std::string method = "multi-position joint";  ///< how it was obtained (the Calibration topic)
  std::string accel_model = "bias";             ///< "bias" or "scale_misalignment"
  std::string source;                           ///< the recording it came from
  std::string created_utc;                      ///< ISO 8601, e.g. 2024-05-01T12:00:00Z
  double latitude_deg = 0.0;                    ///< of the campaign [deg]
  double height_m = 0.0;                        ///< [m]
  std::uint32_t poses = 0;                      ///< static poses used
  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();      ///< [rad/s], as bias.gyro_rad_s
  Eigen::Vector3d gyro_bias_std_rad_s = Eigen::Vector3d::Zero();  ///< 1-sigma [rad/s]
  Eigen::Vector3d accel_bias_m_s2 = Eigen::Vector3d::Zero();      ///< [m/s^2], as bias.accel_m_s2
  Eigen::Vector3d accel_bias_std_m_s2 = Eigen::Vector3d::Zero();  ///< 1-sigma [m/s^2]
  /// corrected accel = accel_matrix * (raw - accel_bias_m_s2); identity for the bias model.
  Eigen::Matrix3d accel_matrix = Eigen::Matrix3d::Identity();
  double gyro_residual_rms_rad_s = 0.0;
  double accel_residual_rms_m_s2 = 0.0;
  /// White-noise densities measured in the poses (datasheet units, as the config's noise keys);
  /// 0 = not measured.
  double gyro_arw_deg_sqrt_h = 0.0;
  double accel_noise_mg_sqrt_hz = 0.0;
};

/// Thrown for an unreadable or invalid calibration file; the message names the file, the key
/// and what is allowed (and the line, for YAML errors).
class CalibrationFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The file's content from a successful calibration (`result.ok`).
[[nodiscard]] CalibrationFile calibration_file_from(const estimator::CalibrationResult& result,
                                                    const std::string& source, double latitude_deg,
                                                    double height_m);

/// Commented YAML; numbers written with 17 significant digits, so that
/// parse_calibration(to_yaml(f)) reproduces every number exactly.
[[nodiscard]] std::string to_yaml(const CalibrationFile& file);

/// Parses YAML text (`origin` names it in messages). Required: gyro_bias_rad_s and
/// accel_bias_m_s2, each element within the bounds of the config key it replaces
/// (bias.gyro_rad_s, bias.accel_m_s2: config::key_bounds()); other keys optional; unknown keys,
/// wrong types and out-of-range values throw CalibrationFileError.
[[nodiscard]] CalibrationFile parse_calibration(const std::string& yaml_text,
                                                const std::string& origin);
/// Reads and parses a file. @throws CalibrationFileError (also when it cannot be read).
[[nodiscard]] CalibrationFile load_calibration(const std::string& path);
/// Writes `to_yaml(file)` to `path` (via path.tmp and a rename). @throws CalibrationFileError.
void save_calibration(const CalibrationFile& file, const std::string& path);

/// Applies the biases to a configuration (config.alignment.gyro_bias_rad_s, accel_bias_m_s2);
/// the accelerometer matrix is not applied by the static aligner (see docs/calibration.md).
void apply_calibration(const CalibrationFile& file, config::Config& config);

/// Exact comparison of every field.
[[nodiscard]] bool operator==(const CalibrationFile& a, const CalibrationFile& b) noexcept;

}  // namespace gyrocompass::tools
