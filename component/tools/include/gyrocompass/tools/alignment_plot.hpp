#pragma once

#include <string>
#include <vector>

#include "gyrocompass/tools/offline_alignment.hpp"

namespace gyrocompass::tools {

/// One row of the simulator's truth CSV (simulate --truth): t_s,heading_deg,pitch_deg,roll_deg,...
struct TruthRow {
  double t_s = 0.0;
  double heading_deg = 0.0;
};

/// Reads the heading column of a truth CSV (a header line naming t_s and heading_deg, then
/// numbers). @throws std::runtime_error naming the file and the line that cannot be read.
[[nodiscard]] std::vector<TruthRow> read_truth_csv(const std::string& path);

/// Draws heading +/- 1 sigma over device time (and the truth heading, when `truth` is not
/// empty) into `png_path` with gnuplot (gnuplot-nox, scripts/setup.sh).
/// @throws std::runtime_error when gnuplot cannot be run or does not write the file.
void plot_alignment(const std::vector<AlignmentSnapshot>& series,
                    const std::vector<TruthRow>& truth, const std::string& png_path);

}  // namespace gyrocompass::tools
