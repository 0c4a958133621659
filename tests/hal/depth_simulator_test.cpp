#include "gyrocompass/hal/sim/depth_simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "gyrocompass/hal/source_error.hpp"
#include "temp_dir.hpp"

namespace gyrocompass::hal::sim {
namespace {

Trajectory dive() {
  Trajectory t;
  t.speed_m_s = 1.0;
  t.depth_changes = {{100.0, 200.0, 30.0}};
  return t;
}

TEST(DepthSimulator, DepthIsMinusTheHeightPlusTheDiveWithBiasAndNoise) {
  DepthSensorModel d;
  d.noise_m = 0.0;
  d.bias_m = 0.25;
  d.lever_arm_b_m = {0.0, 0.0, 0.4};  // 0.4 m below the IMU
  DepthSimulator depth(TrajectoryModel(dive()), -50.0, d, 1);
  for (int k = 0; k < 4000; ++k) {
    const DepthSample s = depth.next();
    const double expected =
        50.0 + 0.4 +
        30.0 * 0.5 *
            (1.0 - std::cos(std::numbers::pi * std::clamp((s.t_s - 100.0) / 200.0, 0.0, 1.0)));
    ASSERT_NEAR(s.true_depth_m, expected, 1e-9) << "t = " << s.t_s;
    ASSERT_NEAR(s.depth_m, expected + 0.25, 1e-9);
  }
}

TEST(DepthSimulator, NoiseSigmaMatchesTheConfiguration) {
  DepthSensorModel d;
  d.noise_m = 0.02;
  DepthSimulator depth(TrajectoryModel(dive()), 0.0, d, 9);
  const int n = 10000;
  double sum = 0.0;
  double sum2 = 0.0;
  for (int k = 0; k < n; ++k) {
    const DepthSample s = depth.next();
    EXPECT_EQ(s.sigma_m, 0.02);
    const double e = s.depth_m - s.true_depth_m;
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / n;
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 0.02, 0.0008);
  EXPECT_NEAR(mean, 0.0, 0.001);
}

TEST(DepthSimulator, OutOfRangeSettingsNameTheKeyAndTheRange) {
  DepthSensorModel d;
  d.rate_hz = -1.0;
  try {
    const DepthSimulator depth(TrajectoryModel(dive()), 0.0, d, 1);
    FAIL() << "no error";
  } catch (const SourceError& e) {
    EXPECT_STREQ(e.what(),
                 "invalid depth sensor setting depth_sensor.rate_hz = -1: expected (0, 100] Hz");
  }
}

TEST(DepthSimulator, CsvHasTheDocumentedColumns) {
  test::TempDir dir;
  DepthSensorModel d;
  d.rate_hz = 2.0;
  d.noise_m = 0.0;
  DepthSimulator depth(TrajectoryModel(dive()), -10.0, d, 1);
  const std::string path = (dir / "depth.csv").string();
  EXPECT_EQ(write_depth_csv(path, depth, 3.0), 7u);
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 8u);
  EXPECT_EQ(lines[0], "t_s,depth_m,sigma_m");
  EXPECT_EQ(lines[1], "0.000000,10.000000,0.000000");
  EXPECT_EQ(lines[7], "3.000000,10.000000,0.000000");
}

}  // namespace
}  // namespace gyrocompass::hal::sim
