#pragma once

#include <filesystem>
#include <string_view>

namespace gyrocompass::hal {

/// On-disk formats of an IMU recording.
enum class RecordingFormat {
  kKvh,  ///< raw Format A bytes as the device sends them
  kCsv,  ///< text `t_s,gx,gy,gz,ax,ay,az` [s, rad/s, m/s^2]
};

/// "kvh" or "csv".
[[nodiscard]] std::string_view to_string(RecordingFormat format) noexcept;

/// Parses "kvh" or "csv" (case-insensitive); throws SourceError naming the value and the allowed
/// forms; `key` is the option name quoted in the message.
[[nodiscard]] RecordingFormat parse_recording_format(std::string_view value,
                                                     std::string_view key = "format");

/// By extension: ".csv" (any case) -> kCsv, anything else -> kKvh.
[[nodiscard]] RecordingFormat recording_format_for_path(const std::filesystem::path& path);

}  // namespace gyrocompass::hal
