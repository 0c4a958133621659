#pragma once

#include <optional>

#include "gyrocompass/component/calibration_record.hpp"
#include "gyrocompass/config/config.hpp"
#include "gyrocompass/tools/calibration_file.hpp"

namespace gyrocompass::app {

/// Reads `config.calibration_file` (set by --calibration or the config key
/// bias.calibration_file) and applies its biases to `config` (they replace bias.gyro_rad_s and
/// bias.accel_m_s2). Returns the file's content, or nothing when no file is configured.
/// @throws tools::CalibrationFileError naming the file for an unreadable or invalid file.
std::optional<tools::CalibrationFile> apply_configured_calibration(config::Config& config);

/// What the Calibration topic says about a calibration file: its biases and sigmas, its method,
/// poses and created_utc (as the computation time; 0 when it is not an ISO 8601 UTC time).
[[nodiscard]] component::CalibrationRecord calibration_record(const tools::CalibrationFile& file);

}  // namespace gyrocompass::app
