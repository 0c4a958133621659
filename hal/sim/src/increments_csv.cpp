#include "gyrocompass/hal/sim/increments_csv.hpp"

#include <cstdio>
#include <memory>
#include <string_view>

#include "gyrocompass/common/atomic_file.hpp"
#include "gyrocompass/hal/sim/increment_generator.hpp"
#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::hal::sim {

std::uint64_t write_increments_csv(const SimConfig& config, const std::filesystem::path& path) {
  validate(config);
  if (!config.poses.empty()) {
    throw SourceError("increments CSV of a multi-pose simulation is not supported");
  }
  const std::uint64_t lines = frame_limit(config);
  if (lines == 0) {
    throw SourceError("cannot write an unlimited simulation to '" + path.string() +
                      "': set a duration > 0");
  }
  IncrementGenerator generator(effective_trajectory(config), config.lat_deg, config.height_m,
                               config.rate_hz, imu_error_model(config));
  try {
    common::AtomicFile file(path);  // temporary file, fsync, rename: never a torn file
    file.write(std::string_view("t_s,dthx,dthy,dthz,dvx,dvy,dvz\n"));
    char line[256];
    for (std::uint64_t i = 0; i < lines; ++i) {
      const ImuIncrement inc = generator.next();
      const int n =
          std::snprintf(line, sizeof line, "%.9f,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", inc.t_s,
                        inc.dtheta_rad.x(), inc.dtheta_rad.y(), inc.dtheta_rad.z(), inc.dv_m_s.x(),
                        inc.dv_m_s.y(), inc.dv_m_s.z());
      file.write(line, static_cast<std::size_t>(n));
    }
    file.commit();
  } catch (const common::AtomicFileError& e) {
    throw SourceError(std::string("cannot write increments CSV: ") + e.what());
  }
  return lines;
}

}  // namespace gyrocompass::hal::sim
