#pragma once

#include <cstdint>
#include <filesystem>

#include "gyrocompass/hal/sim/sim_config.hpp"

namespace gyrocompass::hal::sim {

/// Writes the simulation as increments CSV: header `t_s,dthx,dthy,dthz,dvx,dvy,dvz`, one line
/// per interval with its end time [s], delta angle [rad] and delta velocity [m/s] in body axes
/// (with the configured errors, quanta and coloured noise). Plays back as
/// file://X.csv?format=csv&rotfmt=delta. Returns the number of lines after the header. Throws
/// SourceError for an invalid or unlimited config, or a file that cannot be written.
std::uint64_t write_increments_csv(const SimConfig& config, const std::filesystem::path& path);

}  // namespace gyrocompass::hal::sim
