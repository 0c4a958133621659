#include "gyrocompass/hal/sim/truth_csv.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string_view>

#include "gyrocompass/common/atomic_file.hpp"
#include "gyrocompass/common/units.hpp"
#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::hal::sim {

void write_truth_csv(const std::string& path, const TrajectoryModel& model, double duration_s,
                     double rate_hz) {
  if (!(rate_hz > 0.0 && rate_hz <= common::kMaxImuRate_hz)) {
    throw SourceError("write_truth_csv: rate " + std::to_string(rate_hz) +
                      " Hz is not in (0, 10000] Hz");
  }
  try {
    common::AtomicFile file(path);  // temporary file, fsync, rename: never a torn file
    file.write(std::string_view(
        "t_s,heading_deg,pitch_deg,roll_deg,north_m,east_m,down_m,v_north_m_s,v_east_m_s,"
        "v_down_m_s,north_from_start_m,east_from_start_m,down_from_start_m\n"));
    const Eigen::Vector3d start_m = model.at(0.0).position_n_m;
    const auto lines = static_cast<std::uint64_t>(std::floor(duration_s * rate_hz + 1e-9)) + 1;
    char line[512];
    for (std::uint64_t i = 0; i < lines; ++i) {
      const double t_s = static_cast<double>(i) / rate_hz;
      const TrajectoryModel::State s = model.at(t_s);
      double heading = std::fmod(s.heading_deg, 360.0);
      if (heading < 0.0) heading += 360.0;
      const Eigen::Vector3d& v = s.velocity_n_m_s;
      const Eigen::Vector3d from_start = s.position_n_m - start_m;
      const int n = std::snprintf(
          line, sizeof line, "%.6f,%.9f,%.9f,%.9f,%.6f,%.6f,%.6f,%.9f,%.9f,%.9f,%.6f,%.6f,%.6f\n",
          t_s, heading, s.pitch_deg, s.roll_deg, s.position_n_m.x(), s.position_n_m.y(),
          s.position_n_m.z(), v.x(), v.y(), v.z(), from_start.x(), from_start.y(), from_start.z());
      if (n > 0 && static_cast<std::size_t>(n) < sizeof line) {
        file.write(line, static_cast<std::size_t>(n));
      }
    }
    file.commit();
  } catch (const common::AtomicFileError& e) {
    throw SourceError(std::string("cannot write the truth file: ") + e.what());
  }
}

}  // namespace gyrocompass::hal::sim
