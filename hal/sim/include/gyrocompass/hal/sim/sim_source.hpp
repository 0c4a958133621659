#pragma once

#include <memory>

#include "gyrocompass/hal/imu_source.hpp"
#include "gyrocompass/hal/sim/sim_config.hpp"

namespace gyrocompass::hal::sim {

/// The simulator as an ImuSource: a KvhStreamSource over a SimChannel, decoded at
/// config.rate_hz / config.rotation and paced by config.speed. Throws SourceError if `config`
/// is invalid.
[[nodiscard]] std::unique_ptr<ImuSource> make_sim_source(const SimConfig& config);

}  // namespace gyrocompass::hal::sim
