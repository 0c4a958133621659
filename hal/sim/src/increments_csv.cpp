#include "gyrocompass/hal/sim/increments_csv.hpp"

#include <cstdio>
#include <memory>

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
  ImuErrorModel errors;
  errors.arw_deg_sqrt_h = config.arw_deg_sqrt_h;
  errors.accel_noise_mg_sqrt_hz = config.accel_noise_mg_sqrt_hz;
  errors.gyro_bias_deg_h = config.gyro_bias_deg_h;
  errors.accel_bias_mg = config.accel_bias_mg;
  errors.gyro_quantum_rad = config.gyro_quantum_rad;
  errors.accel_quantum_m_s = config.accel_quantum_m_s;
  errors.seed = config.seed;
  IncrementGenerator generator(effective_trajectory(config), config.lat_deg, config.height_m,
                               config.rate_hz, errors);
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "w"),
                                                             &std::fclose);
  if (!file) throw SourceError("cannot write '" + path.string() + "'");
  std::fputs("t_s,dthx,dthy,dthz,dvx,dvy,dvz\n", file.get());
  for (std::uint64_t i = 0; i < lines; ++i) {
    const ImuIncrement inc = generator.next();
    std::fprintf(file.get(), "%.9f,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", inc.t_s,
                 inc.dtheta_rad.x(), inc.dtheta_rad.y(), inc.dtheta_rad.z(), inc.dv_m_s.x(),
                 inc.dv_m_s.y(), inc.dv_m_s.z());
  }
  if (std::ferror(file.get()) != 0) throw SourceError("error writing '" + path.string() + "'");
  return lines;
}

}  // namespace gyrocompass::hal::sim
