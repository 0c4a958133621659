#pragma once
// The DVL and depth logs merged by time into an IMU replay (`align --velocity / --depth`).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "gyrocompass/estimator/alignment/aligner.hpp"
#include "gyrocompass/tools/aiding_csv.hpp"

namespace gyrocompass::tools {

/// Rows of one aiding file as the replay handled them.
struct AidingFileCounters {
  std::uint64_t rows = 0;       ///< rows read from the file
  std::uint64_t handed = 0;     ///< handed to the aligner (add_velocity / add_depth)
  std::uint64_t after_end = 0;  ///< later than the last IMU sample: never handed
};

/// Hands each row to the aligner once the IMU device time reaches it. The aiding files' t_s is
/// on the aiding time base: device time (ImuSample::t_ns, 0 at the first sample) =
/// t_s - device_offset_s, i.e. device_offset_s is the aiding time of the first IMU sample (for
/// the simulator one IMU interval, 1 / rate: t = 0 is the start of the first interval).
class AidingReplay {
 public:
  /// Either path may be empty (that input is not replayed).
  /// @throws AidingCsvError for a file that cannot be opened or lacks a column.
  AidingReplay(const std::string& velocity_path, const std::string& depth_path,
               double device_offset_s);

  /// Hands every row with a device time <= t_ns to `aligner`.
  /// @throws AidingCsvError for a bad row (read as the replay reaches it).
  void feed_until(std::int64_t t_ns, estimator::Aligner& aligner);
  /// Reads the rest of the files (after the last IMU sample), counting them as after_end.
  void finish();

  /// The aiding time base of a device time [s].
  [[nodiscard]] double aiding_time_s(std::int64_t t_ns) const noexcept;
  [[nodiscard]] bool has_velocity() const noexcept { return has_velocity_; }
  [[nodiscard]] bool has_depth() const noexcept { return has_depth_; }
  [[nodiscard]] const AidingFileCounters& velocity_counters() const noexcept { return velocity_n_; }
  [[nodiscard]] const AidingFileCounters& depth_counters() const noexcept { return depth_n_; }

 private:
  [[nodiscard]] std::int64_t device_t_ns(double t_s) const noexcept;

  double device_offset_s_ = 0.0;
  bool has_velocity_ = false;
  bool has_depth_ = false;
  std::unique_ptr<DvlCsvReader> velocity_;
  std::unique_ptr<DepthCsvReader> depth_;
  std::optional<DvlRow> next_velocity_;
  std::optional<DepthRow> next_depth_;
  AidingFileCounters velocity_n_;
  AidingFileCounters depth_n_;
};

}  // namespace gyrocompass::tools
