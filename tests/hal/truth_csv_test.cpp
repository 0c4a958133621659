#include "gyrocompass/hal/sim/truth_csv.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "gyrocompass/hal/source_error.hpp"
#include "temp_dir.hpp"

namespace gyrocompass::hal::sim {
namespace {

TEST(TruthCsv, WritesTheHeaderAndOneLinePerTenthOfASecond) {
  test::TempDir dir;
  Trajectory t;
  t.heading_deg = -10.0;
  t.maneuvers.push_back({0.0, 1.0, 90.0, 0.0, 0.0});
  const TrajectoryModel model(t);
  const std::string path = (dir / "truth.csv").string();
  write_truth_csv(path, model, 2.0);
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 22u);
  EXPECT_EQ(lines[0], "t_s,heading_deg,pitch_deg,roll_deg,north_m,east_m,down_m");
  EXPECT_EQ(lines[1].substr(0, 22), "0.000000,350.000000000");  // wrapped to [0, 360)
  EXPECT_EQ(lines[21].substr(0, 21), "2.000000,80.000000000");
}

TEST(TruthCsv, UnwritablePathThrows) {
  const TrajectoryModel model(Trajectory{});
  EXPECT_THROW(write_truth_csv("/nonexistent-dir/x.csv", model, 1.0), SourceError);
}

}  // namespace
}  // namespace gyrocompass::hal::sim
