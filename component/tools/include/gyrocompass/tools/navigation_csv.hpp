#pragma once
// `align --navigation FILE`: the filter's navigation solution over a replay, one CSV row per
// call (align writes one per second of device time and one after the last sample), written
// atomically (common/atomic_file.hpp) at commit(). Columns: docs/align.md.

#include <memory>
#include <string>

#include "gyrocompass/estimator/aiding.hpp"
#include "gyrocompass/estimator/alignment/alignment_state.hpp"

namespace gyrocompass::common {
class AtomicFile;
}

namespace gyrocompass::tools {

/// The header line, without its newline.
inline constexpr const char* kNavigationCsvHeader =
    "t_s,device_t_s,state,valid,velocity_aided,depth_aided,"
    "v_north_m_s,v_east_m_s,v_down_m_s,v_north_std_m_s,v_east_std_m_s,v_down_std_m_s,"
    "north_m,east_m,down_m,north_std_m,east_std_m,down_std_m,distance_m,"
    "velocity_received,velocity_used,velocity_rejected,velocity_invalid,velocity_stale,"
    "depth_received,depth_used,depth_rejected,depth_invalid,depth_stale";

class NavigationCsv {
 public:
  /// @throws std::runtime_error naming the path when it cannot be created.
  explicit NavigationCsv(const std::string& path);
  ~NavigationCsv();
  NavigationCsv(const NavigationCsv&) = delete;
  NavigationCsv& operator=(const NavigationCsv&) = delete;

  /// One row: t_s on the aiding time base, device_t_s (0 at the first IMU sample) [s].
  void add(double t_s, double device_t_s, estimator::AlignmentState state,
           const estimator::NavigationSolution& navigation);
  /// Puts the file in place. @throws std::runtime_error naming the path.
  void commit();

 private:
  std::string path_;
  std::unique_ptr<common::AtomicFile> file_;
};

}  // namespace gyrocompass::tools
