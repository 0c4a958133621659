#pragma once
// Readers of the aiding logs that `align --velocity / --depth` replays: a DVL CSV and a depth
// CSV (the formats `gyrocompass simulate --dvl / --depth` writes), streamed row by row, columns
// found by header name (any order, extra columns ignored). Format: docs/align.md.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace gyrocompass::tools {

namespace detail {
class CsvRows;
}

/// A bad aiding file: the message names the file, the line, the column, the value and what is
/// allowed, e.g. "DVL file 'dvl.csv' line 7: column sigma_m_s = '0': expected > 0 on a valid
/// row".
class AidingCsvError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One DVL ping as read.
struct DvlRow {
  double t_s = 0.0;  ///< ping time, the aiding time base [s]
  Eigen::Vector3d velocity_d_m_s = Eigen::Vector3d::Zero();  ///< DVL frame [m/s] (NaN if invalid)
  Eigen::Vector3d sigma_m_s = Eigen::Vector3d::Zero();       ///< 1-sigma per axis [m/s]
  bool valid = true;                                         ///< bottom lock
  std::uint64_t line = 0;                                    ///< line in the file (1 = header)
};

/// One depth reading as read.
struct DepthRow {
  double t_s = 0.0;      ///< [s]
  double depth_m = 0.0;  ///< positive down [m]
  double sigma_m = 0.0;  ///< 1-sigma [m]
  bool valid = true;
  std::uint64_t line = 0;
};

/// Columns t_s, vx_m_s, vy_m_s, vz_m_s, and sigma_m_s or all of sigma_x_m_s, sigma_y_m_s,
/// sigma_z_m_s (the per-axis columns win when both are there); valid (1/0, default 1) optional.
/// t_s strictly increasing and finite; on a valid row the velocity finite and the sigmas finite
/// and > 0; an invalid row's numbers may be `nan` (they must still parse).
class DvlCsvReader {
 public:
  /// @throws AidingCsvError (cannot open, no header, a missing column).
  explicit DvlCsvReader(const std::string& path);
  ~DvlCsvReader();
  DvlCsvReader(const DvlCsvReader&) = delete;
  DvlCsvReader& operator=(const DvlCsvReader&) = delete;

  /// The next row; nullopt at the end. @throws AidingCsvError for a bad row.
  std::optional<DvlRow> next();

 private:
  std::unique_ptr<detail::CsvRows> rows_;
  std::size_t t_ = 0;
  std::size_t v_[3] = {0, 0, 0};
  std::size_t sigma_[3] = {0, 0, 0};  // all three the same column with sigma_m_s
  std::optional<std::size_t> valid_;
  std::optional<double> last_t_s_;
};

/// Columns t_s, depth_m, sigma_m; valid (1/0, default 1) optional. Rules as for the DVL.
class DepthCsvReader {
 public:
  explicit DepthCsvReader(const std::string& path);
  ~DepthCsvReader();
  DepthCsvReader(const DepthCsvReader&) = delete;
  DepthCsvReader& operator=(const DepthCsvReader&) = delete;

  std::optional<DepthRow> next();

 private:
  std::unique_ptr<detail::CsvRows> rows_;
  std::size_t t_ = 0;
  std::size_t depth_ = 0;
  std::size_t sigma_ = 0;
  std::optional<std::size_t> valid_;
  std::optional<double> last_t_s_;
};

}  // namespace gyrocompass::tools
