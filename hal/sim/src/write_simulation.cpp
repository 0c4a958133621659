#include "gyrocompass/hal/sim/write_simulation.hpp"

#include "gyrocompass/hal/recording_writers.hpp"
#include "gyrocompass/hal/sim/sim_channel.hpp"
#include "gyrocompass/hal/sim/sim_source.hpp"
#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::hal::sim {

std::uint64_t write_simulation(const SimConfig& config, const std::filesystem::path& path,
                               RecordingFormat format) {
  validate(config);
  if (frame_limit(config) == 0) {
    throw SourceError("cannot write an unlimited simulation to '" + path.string() +
                      "': set a duration > 0");
  }
  SimConfig fast = config;
  fast.speed = PlaybackSpeed::max();
  if (format == RecordingFormat::kKvh) {
    SimChannel channel(fast);
    return write_kvh_recording(channel, path) / kFormatASize;
  }
  const auto source = make_sim_source(fast);
  return write_csv_recording(*source, path);
}

std::uint64_t write_simulation(const SimConfig& config, const std::filesystem::path& path) {
  return write_simulation(config, path, recording_format_for_path(path));
}

}  // namespace gyrocompass::hal::sim
