#include "gyrocompass/hal/sim/sim_source.hpp"

#include "gyrocompass/hal/kvh_stream_source.hpp"
#include "gyrocompass/hal/sim/sim_channel.hpp"

namespace gyrocompass::hal::sim {

std::unique_ptr<ImuSource> make_sim_source(const SimConfig& config) {
  return std::make_unique<KvhStreamSource>(std::make_unique<SimChannel>(config),
                                           KvhDecoderConfig{config.rate_hz, config.rotation},
                                           config.speed);
}

}  // namespace gyrocompass::hal::sim
