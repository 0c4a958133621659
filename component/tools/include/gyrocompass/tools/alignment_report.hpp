#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "gyrocompass/tools/offline_alignment.hpp"

namespace gyrocompass::tools {

/// The `align --json` object: state, heading_deg, heading_std_deg, pitch_deg, pitch_std_deg,
/// roll_deg, roll_std_deg (null without an estimate), samples (in the average), samples_read,
/// samples_invalid, window_s, averaging_s, progress, latitude_deg, height_m, motion_restarts,
/// fault_reason, source, source_health {decoder counters}, method ("triad"|"filter"), end
/// ("end of stream", "aligned", "duration", "stopped") and, for the filter, motion,
/// gyro_bias_deg_h, gyro_bias_std_deg_h, accel_bias_mg, accel_bias_std_mg ([x, y, z]) and,
/// with aiding files (--velocity, --depth), navigation {valid, velocity_aided, depth_aided,
/// device_t_s, velocity_ned_m_s, velocity_std_m_s, position_ned_m, position_std_m, distance_m,
/// velocity {received, used, rejected, invalid, stale[, file_rows, handed, after_end]}, depth
/// {...}}.
[[nodiscard]] nlohmann::json alignment_json(const OfflineAlignment& result);

/// One `align --every` line: t_s, state, heading_deg, heading_std_deg, pitch_deg, roll_deg
/// (null without an estimate) and, for the filter, gyro_bias_deg_h, gyro_bias_std_deg_h
/// ([x, y, z]) and motion ("unknown", "still", "swaying", "maneuvering").
[[nodiscard]] nlohmann::json snapshot_json(const AlignmentSnapshot& snapshot);

/// A readable multi-line summary of the same.
[[nodiscard]] std::string alignment_text(const OfflineAlignment& result);

}  // namespace gyrocompass::tools
