// Moving-base sim:// options, the YAML trajectory file, and the frames they produce.
#include "gyrocompass/hal/sim/trajectory_options.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "gyrocompass/hal/sim/sim_frame_generator.hpp"
#include "gyrocompass/hal/sim/sim_options.hpp"
#include "gyrocompass/hal/source_error.hpp"
#include "source_error_text.hpp"
#include "temp_dir.hpp"

namespace gyrocompass::hal::sim {
namespace {

/// The SourceError text of sim_config_from_options(options) ("(no error)" when it accepts them).
std::string error_of(const std::map<std::string, std::string>& options) {
  return test::error_of([&] { (void)sim_config_from_options(options); });
}

TEST(TrajectoryOptions, CommonCasesFillTheTrajectory) {
  const SimConfig c = sim_config_from_options({{"heading", "90"},
                                               {"sway_roll", "2,7"},
                                               {"sway_pitch", "1,9,30"},
                                               {"heave", "0.3,6"},
                                               {"surge", "0.5,10"},
                                               {"lever_arm", "1.1,0,-0.2"},
                                               {"turn", "10,20,180;50,20,-180"},
                                               {"tilt", "80,5,30,0"},
                                               {"gyro_quantum", "4.8e-7"}});
  const Trajectory& t = c.trajectory;
  EXPECT_DOUBLE_EQ(t.roll.amplitude_deg, 2.0);
  EXPECT_DOUBLE_EQ(t.roll.period_s, 7.0);
  EXPECT_DOUBLE_EQ(t.pitch.phase_deg, 30.0);
  EXPECT_DOUBLE_EQ(t.down.amplitude_m, 0.3);
  EXPECT_NEAR(t.east.amplitude_m, 0.5, 1e-12);  // surge follows the base heading (east)
  EXPECT_DOUBLE_EQ(t.north.amplitude_m, 0.0);
  EXPECT_DOUBLE_EQ(t.lever_arm_b_m.x(), 1.1);
  EXPECT_DOUBLE_EQ(t.lever_arm_b_m.z(), -0.2);
  ASSERT_EQ(t.maneuvers.size(), 3u);
  EXPECT_DOUBLE_EQ(t.maneuvers[1].heading_deg, -180.0);
  EXPECT_DOUBLE_EQ(t.maneuvers[2].pitch_deg, 30.0);
  EXPECT_DOUBLE_EQ(c.gyro_quantum_rad, 4.8e-7);
  EXPECT_TRUE(uses_increments(c));
}

TEST(TrajectoryOptions, ErrorsNameTheKeyValueAndRange) {
  std::string e = error_of({{"sway_roll", "120,7"}});
  EXPECT_NE(e.find("'120'"), std::string::npos) << e;
  EXPECT_NE(e.find("sway_roll amplitude"), std::string::npos) << e;
  EXPECT_NE(e.find("[0, 90] deg"), std::string::npos) << e;
  e = error_of({{"heave", "0.3,0"}});
  EXPECT_NE(e.find("heave period"), std::string::npos) << e;
  EXPECT_NE(e.find("(0, 1e+06] s"), std::string::npos) << e;
  e = error_of({{"turn", "10,20"}});
  EXPECT_NE(e.find("'turn'"), std::string::npos) << e;
  EXPECT_NE(e.find("start,duration,angle"), std::string::npos) << e;
  e = error_of({{"tilt", "1,0,5,0"}});
  EXPECT_NE(e.find("tilt duration"), std::string::npos) << e;
  e = error_of({{"lever_arm", "1,2"}});
  EXPECT_NE(e.find("x,y,z [m]"), std::string::npos) << e;
  e = error_of({{"gyro_quantum", "1"}});
  EXPECT_NE(e.find("[0, 0.01] rad"), std::string::npos) << e;
  e = error_of({{"sway_rol", "1,2"}});
  EXPECT_NE(e.find("sway_rol"), std::string::npos) << e;
}

TEST(TrajectoryOptions, YamlFileMirrorsTheStruct) {
  test::TempDir dir;
  const std::string path = (dir / "t.yaml").string();
  std::ofstream(path) << "heading_deg: 45\n"
                         "sway:\n  roll: {amplitude_deg: 2, period_s: 7}\n"
                         "  yaw: {amplitude_deg: 0.5, period_s: 15, phase_deg: 90}\n"
                         "maneuvers:\n  - {start_s: 150, duration_s: 20, heading_deg: 180}\n"
                         "translation:\n  down: {amplitude_m: 0.3, period_s: 6}\n"
                         "lever_arm_m: [1.1, 0, 0]\n";
  const Trajectory t = load_trajectory_yaml(path);
  EXPECT_DOUBLE_EQ(t.heading_deg, 45.0);
  EXPECT_DOUBLE_EQ(t.roll.period_s, 7.0);
  EXPECT_DOUBLE_EQ(t.yaw.phase_deg, 90.0);
  ASSERT_EQ(t.maneuvers.size(), 1u);
  EXPECT_DOUBLE_EQ(t.maneuvers[0].heading_deg, 180.0);
  EXPECT_DOUBLE_EQ(t.down.amplitude_m, 0.3);
  EXPECT_DOUBLE_EQ(t.lever_arm_b_m.x(), 1.1);
  const SimConfig c = sim_config_from_options({{"trajectory", path}, {"pitch", "3"}});
  EXPECT_DOUBLE_EQ(c.heading_deg, 45.0);
  EXPECT_DOUBLE_EQ(c.pitch_deg, 3.0);
  EXPECT_DOUBLE_EQ(c.trajectory.roll.amplitude_deg, 2.0);
}

TEST(TrajectoryOptions, YamlErrorsNameTheFileAndKey) {
  test::TempDir dir;
  const std::string path = (dir / "bad.yaml").string();
  std::ofstream(path) << "sway:\n  rol: {amplitude_deg: 2, period_s: 7}\n";
  try {
    (void)load_trajectory_yaml(path);
    FAIL() << "expected SourceError";
  } catch (const SourceError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("unknown key 'sway.rol'"), std::string::npos) << what;
  }
  std::ofstream(path) << "sway:\n  roll: {amplitude_deg: 2}\n";
  try {
    (void)load_trajectory_yaml(path);
    FAIL() << "expected SourceError";
  } catch (const SourceError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("sway.roll.period_s"), std::string::npos) << what;
  }
  EXPECT_THROW((void)load_trajectory_yaml((dir / "missing.yaml").string()), SourceError);
}

TEST(TrajectoryOptions, MovingFramesCarryTheIncrements) {
  SimConfig c;
  c.arw_deg_sqrt_h = 0.0;
  c.accel_noise_mg_sqrt_hz = 0.0;
  c.rate_hz = 200.0;
  c.duration_s = 1.0;
  c.trajectory.yaw = {5.0, 4.0, 0.0};
  SimFrameGenerator delta(c);
  c.rotation = RotationFormat::kRate;
  SimFrameGenerator rate(c);
  IncrementGenerator reference(effective_trajectory(c), c.lat_deg, c.height_m, c.rate_hz,
                               ImuErrorModel{0.0, 0.0, {}, {}, 0.0, 0.0, 1});
  for (int k = 0; k < 200; ++k) {
    const KvhFrame a = delta.next();
    const KvhFrame b = rate.next();
    const ImuIncrement inc = reference.next();
    for (std::size_t i = 0; i < 3; ++i) {
      const int axis = static_cast<int>(i);
      EXPECT_FLOAT_EQ(a.gyro[i], static_cast<float>(inc.dtheta_rad[axis]));
      EXPECT_FLOAT_EQ(b.gyro[i], static_cast<float>(inc.dtheta_rad[axis] * 200.0));
      EXPECT_FLOAT_EQ(a.accel_g[i], static_cast<float>(inc.dv_m_s[axis] * 200.0 / 9.80665));
    }
  }
  EXPECT_TRUE(delta.finished());
}

TEST(TrajectoryOptions, PosesAndMotionDoNotMix) {
  SimConfig c;
  c.poses.push_back({});
  c.trajectory.roll = {1.0, 5.0, 0.0};
  EXPECT_THROW(validate(c), SourceError);
}

}  // namespace
}  // namespace gyrocompass::hal::sim
