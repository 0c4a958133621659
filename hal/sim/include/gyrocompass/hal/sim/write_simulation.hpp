#pragma once

#include <cstdint>
#include <filesystem>

#include "gyrocompass/hal/recording_format.hpp"
#include "gyrocompass/hal/sim/sim_config.hpp"

namespace gyrocompass::hal::sim {

/// Writes a whole simulation to `path` as fast as possible (config.speed is ignored):
/// kKvh = the raw Format A bytes, kCsv = decoded samples (see write_csv_recording()).
/// Requires a finite duration (config.duration_s > 0). Returns the frames written
/// (= round(duration_s * rate_hz)). Throws SourceError for an invalid config or an I/O error
/// naming the path.
std::uint64_t write_simulation(const SimConfig& config, const std::filesystem::path& path,
                               RecordingFormat format);

/// Same, format chosen by extension (.csv -> csv, anything else kvh).
std::uint64_t write_simulation(const SimConfig& config, const std::filesystem::path& path);

}  // namespace gyrocompass::hal::sim
