#include "gyrocompass/hal/sim/truth_csv.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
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
  EXPECT_EQ(lines[0],
            "t_s,heading_deg,pitch_deg,roll_deg,north_m,east_m,down_m,v_north_m_s,v_east_m_s,"
            "v_down_m_s,north_from_start_m,east_from_start_m,down_from_start_m");
  EXPECT_EQ(lines[1].substr(0, 22), "0.000000,350.000000000");  // wrapped to [0, 360)
  EXPECT_EQ(lines[21].substr(0, 21), "2.000000,80.000000000");
}

std::vector<double> fields(const std::string& line) {
  std::vector<double> out;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) out.push_back(std::stod(field));
  return out;
}

TEST(TruthCsv, VelocityAndPositionFromTheStartFollowTheModel) {
  test::TempDir dir;
  Trajectory t;
  t.heading_deg = 90.0;
  t.speed_m_s = 1.0;
  t.lever_arm_b_m = {2.0, 0.0, 0.0};
  t.current_n_m_s = {0.1, 0.0, 0.0};
  t.depth_changes = {{0.0, 10.0, 5.0}};
  t.maneuvers.push_back({20.0, 10.0, -90.0, 0.0, 0.0});
  const TrajectoryModel model(t);
  const std::string path = (dir / "truth.csv").string();
  write_truth_csv(path, model, 60.0);
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 602u);
  const std::vector<double> first = fields(lines[1]);
  ASSERT_EQ(first.size(), 13u);
  EXPECT_DOUBLE_EQ(first[4], 0.0);  // IMU at the lever arm east of the centre
  EXPECT_DOUBLE_EQ(first[5], 2.0);
  for (int c = 10; c < 13; ++c) EXPECT_EQ(first[static_cast<std::size_t>(c)], 0.0);
  for (const std::size_t row : {50u, 250u, 600u}) {
    const std::vector<double> f = fields(lines[row + 1]);
    ASSERT_EQ(f.size(), 13u);
    const TrajectoryModel::State s = model.at(f[0]);
    for (int i = 0; i < 3; ++i) {
      const auto c = static_cast<std::size_t>(i);
      EXPECT_NEAR(f[7 + c], s.velocity_n_m_s[i], 1e-9);
      EXPECT_NEAR(f[10 + c], s.position_n_m[i] - model.at(0.0).position_n_m[i], 1e-6);
      EXPECT_NEAR(f[4 + c], s.position_n_m[i], 1e-6);
    }
  }
  const std::vector<double> last = fields(lines.back());
  EXPECT_NEAR(last[1], 0.0, 1e-9);   // heading north after the -90 deg turn
  EXPECT_NEAR(last[7], 1.1, 1e-9);   // 1 m/s north plus the current
  EXPECT_NEAR(last[12], 5.0, 1e-6);  // the 5 m dive
}

TEST(TruthCsv, UnwritablePathThrows) {
  const TrajectoryModel model(Trajectory{});
  EXPECT_THROW(write_truth_csv("/nonexistent-dir/x.csv", model, 1.0), SourceError);
}

}  // namespace
}  // namespace gyrocompass::hal::sim
