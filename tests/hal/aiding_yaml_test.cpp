// The navigation keys of the trajectory YAML: travel (speed, depth changes, current) and the
// dvl / depth_sensor sections; errors name the file, the key and the allowed range.
#include "gyrocompass/hal/sim/aiding_yaml.hpp"

#include <gtest/gtest.h>

#include <string>

#include "gyrocompass/hal/sim/trajectory_options.hpp"
#include "gyrocompass/hal/source_error.hpp"
#include "source_error_text.hpp"
#include "temp_dir.hpp"

namespace gyrocompass::hal::sim {
namespace {

std::string write(const test::TempDir& dir, const char* name, std::string_view text) {
  const auto path = dir / name;
  test::write_text(path, text);
  return path.string();
}

using test::error_of;  // source_error_text.hpp: the SourceError text f() throws

TEST(AidingYaml, ReadsTravelAndSensorSections) {
  test::TempDir dir;
  const auto path = write(dir, "nav.yaml",
                          "heading_deg: 90\n"
                          "speed_m_s: 0.5\n"
                          "speed_changes:\n"
                          "  - {start_s: 10, duration_s: 20, delta_m_s: 0.5}\n"
                          "depth_changes:\n"
                          "  - {start_s: 60, duration_s: 120, delta_m: 25}\n"
                          "current_m_s: [0.1, -0.2, 0]\n"
                          "dvl:\n"
                          "  rate_hz: 8\n"
                          "  noise_m_s: 0.005\n"
                          "  scale_error: 0.002\n"
                          "  mount_rpy_deg: [0, 0, 45]\n"
                          "  misalignment_deg: [0.1, -0.1, 0.5]\n"
                          "  lever_arm_m: [0.3, 0, 0.6]\n"
                          "  dropouts: [{start_s: 300, duration_s: 30}]\n"
                          "  dropout_probability: 0.01\n"
                          "  outlier_fraction: 0.01\n"
                          "  outlier_size_m_s: 1\n"
                          "depth_sensor: {rate_hz: 4, noise_m: 0.02, bias_m: 0.1, "
                          "lever_arm_m: [0, 0, -0.2]}\n");
  const Trajectory t = load_trajectory_yaml(path);
  EXPECT_EQ(t.speed_m_s, 0.5);
  ASSERT_EQ(t.speed_changes.size(), 1u);
  EXPECT_EQ(t.speed_changes[0].delta_m_s, 0.5);
  ASSERT_EQ(t.depth_changes.size(), 1u);
  EXPECT_EQ(t.depth_changes[0].delta_m, 25.0);
  EXPECT_EQ(t.current_n_m_s, Eigen::Vector3d(0.1, -0.2, 0.0));
  EXPECT_TRUE(t.travels());
  const AidingSensors s = load_aiding_yaml(path);
  EXPECT_EQ(s.dvl.rate_hz, 8.0);
  EXPECT_EQ(s.dvl.noise_m_s, 0.005);
  EXPECT_EQ(s.dvl.scale_error, 0.002);
  EXPECT_EQ(s.dvl.mount_rpy_deg, Eigen::Vector3d(0.0, 0.0, 45.0));
  EXPECT_EQ(s.dvl.misalignment_deg, Eigen::Vector3d(0.1, -0.1, 0.5));
  EXPECT_EQ(s.dvl.lever_arm_b_m, Eigen::Vector3d(0.3, 0.0, 0.6));
  ASSERT_EQ(s.dvl.dropouts.size(), 1u);
  EXPECT_EQ(s.dvl.dropouts[0].duration_s, 30.0);
  EXPECT_EQ(s.dvl.dropout_probability, 0.01);
  EXPECT_EQ(s.dvl.outlier_fraction, 0.01);
  EXPECT_EQ(s.dvl.outlier_size_m_s, 1.0);
  EXPECT_EQ(s.depth_sensor.rate_hz, 4.0);
  EXPECT_EQ(s.depth_sensor.noise_m, 0.02);
  EXPECT_EQ(s.depth_sensor.bias_m, 0.1);
  EXPECT_EQ(s.depth_sensor.lever_arm_b_m, Eigen::Vector3d(0.0, 0.0, -0.2));
}

TEST(AidingYaml, DefaultsWithoutSections) {
  test::TempDir dir;
  const auto path = write(dir, "plain.yaml", "heading_deg: 10\n");
  const AidingSensors s = load_aiding_yaml(path);
  EXPECT_EQ(s.dvl.rate_hz, 5.0);
  EXPECT_EQ(s.dvl.noise_m_s, 0.01);
  EXPECT_EQ(s.depth_sensor.rate_hz, 10.0);
  EXPECT_FALSE(load_trajectory_yaml(path).travels());
}

TEST(AidingYaml, ErrorsNameTheFileTheKeyAndTheRange) {
  test::TempDir dir;
  const auto file = [&](const char* text) { return write(dir, "bad.yaml", text); };
  std::string p = file("dvl: {rate_hz: 500}\n");
  EXPECT_EQ(
      error_of([&] { (void)load_aiding_yaml(p); }),
      "trajectory file '" + p + "': invalid DVL setting dvl.rate_hz = 500: expected (0, 100] Hz");
  p = file("dvl: {noise: 1}\n");
  EXPECT_NE(error_of([&] { (void)load_aiding_yaml(p); }).find("unknown key 'dvl.noise'"),
            std::string::npos);
  p = file("dvl: {lever_arm_m: [1, 2]}\n");
  EXPECT_EQ(error_of([&] { (void)load_aiding_yaml(p); }),
            "trajectory file '" + p + "': 'dvl.lever_arm_m' must be [x, y, z]");
  p = file("dvl: {dropouts: [{start_s: 1, length_s: 2}]}\n");
  EXPECT_NE(error_of([&] {
              (void)load_aiding_yaml(p);
            }).find("unknown key 'dvl.dropouts[0].length_s' (allowed: start_s, duration_s)"),
            std::string::npos);
  p = file("depth_sensor: {noise_m: abc}\n");
  EXPECT_EQ(error_of([&] { (void)load_aiding_yaml(p); }),
            "trajectory file '" + p + "': 'depth_sensor.noise_m' must be a number");
  p = file("speed_m_s: 25\n");
  EXPECT_EQ(error_of([&] { (void)load_trajectory_yaml(p); }),
            "trajectory file '" + p +
                "': invalid trajectory setting speed_m_s = 25: expected [-20, 20] m/s");
  p = file("depth_changes: [{start_s: 0, duration_s: 0, delta_m: 5}]\n");
  EXPECT_EQ(error_of([&] { (void)load_trajectory_yaml(p); }),
            "trajectory file '" + p +
                "': invalid trajectory setting depth_changes[0].duration_s = 0: expected (0, "
                "100000] s");
  p = file("current_m_s: [0, 11, 0]\n");
  EXPECT_EQ(error_of([&] { (void)load_trajectory_yaml(p); }),
            "trajectory file '" + p +
                "': invalid trajectory setting current_m_s[1] = 11: expected [-10, 10] m/s");
  p = file("speed_changes: {start_s: 1}\n");
  EXPECT_EQ(error_of([&] { (void)load_trajectory_yaml(p); }),
            "trajectory file '" + p + "': 'speed_changes' must be a list");
}

TEST(AidingYaml, SimOptionsForSpeedDiveAndCurrent) {
  Trajectory t;
  apply_trajectory_options(
      {{"surge_speed", "10,20,1;300,20,-1"}, {"dive", "50,100,20"}, {"current", "0.1,0,0"}}, 0.0,
      t);
  ASSERT_EQ(t.speed_changes.size(), 2u);
  EXPECT_EQ(t.speed_changes[1].delta_m_s, -1.0);
  ASSERT_EQ(t.depth_changes.size(), 1u);
  EXPECT_EQ(t.depth_changes[0].delta_m, 20.0);
  EXPECT_EQ(t.current_n_m_s, Eigen::Vector3d(0.1, 0.0, 0.0));
  EXPECT_THROW(apply_trajectory_options({{"surge_speed", "10,20"}}, 0.0, t), SourceError);
  EXPECT_THROW(apply_trajectory_options({{"current", "0,0,50"}}, 0.0, t), SourceError);
}

}  // namespace
}  // namespace gyrocompass::hal::sim
