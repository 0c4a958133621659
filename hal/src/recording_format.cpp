#include "gyrocompass/hal/recording_format.hpp"

#include <string>

#include "gyrocompass/hal/source_error.hpp"
#include "text_util.hpp"

namespace gyrocompass::hal {

std::string_view to_string(RecordingFormat format) noexcept {
  return format == RecordingFormat::kCsv ? "csv" : "kvh";
}

RecordingFormat parse_recording_format(std::string_view value, std::string_view key) {
  if (detail::iequals(value, "kvh")) return RecordingFormat::kKvh;
  if (detail::iequals(value, "csv")) return RecordingFormat::kCsv;
  throw SourceError("invalid value '" + std::string(value) + "' for option '" + std::string(key) +
                    "': expected kvh (raw Format A bytes) or csv (t_s,gx,gy,gz,ax,ay,az)");
}

RecordingFormat recording_format_for_path(const std::filesystem::path& path) {
  return detail::iequals(path.extension().string(), ".csv") ? RecordingFormat::kCsv
                                                            : RecordingFormat::kKvh;
}

}  // namespace gyrocompass::hal
