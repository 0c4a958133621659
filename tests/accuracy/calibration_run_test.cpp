// `gyrocompass calibrate` behind the CLI: a multi-pose KVH capture through the byte path (file
// -> decoder -> detector -> calibration), the report and JSON, the refusal with its reasons.
#include "gyrocompass/tools/calibration_run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "calibration_support.hpp"
#include "gyrocompass/hal/open_source.hpp"
#include "gyrocompass/hal/sim/write_simulation.hpp"
#include "temp_dir.hpp"

namespace gyrocompass::tools {
namespace {

using caltest::kM_S2PerMg;
using caltest::kRadSPerDegH;

TEST(CalibrationRun, KvhCaptureOfTwelvePosesGivesTheBiasesWithinThreeSigma) {
  // GIVEN a 12-pose campaign written as a raw KVH Format A capture
  accuracy_test::TempDir dir("calrun");
  hal::sim::SimConfig config = caltest::twelve_pose_campaign(4);
  hal::sim::write_simulation(config, dir.file("cal.kvh"), hal::RecordingFormat::kKvh);
  // WHEN read back through open_source and calibrated
  const auto source = hal::open_source("file://" + dir.file("cal.kvh"));
  CalibrationRunOptions options;
  options.latitude_deg = 49.0;
  const CalibrationRun run = run_calibration(*source, options);
  // THEN 12 poses and biases within 3 sigma of the simulated ones
  ASSERT_TRUE(run.result.ok) << run.refusal();
  ASSERT_EQ(run.poses.size(), 12u);
  EXPECT_EQ(run.samples, 775000u);
  EXPECT_NEAR(run.rate_hz, 1000.0, 1e-6);
  for (int i = 0; i < 3; ++i) {
    const double g = config.gyro_bias_deg_h[static_cast<std::size_t>(i)] * kRadSPerDegH;
    const double a = config.accel_bias_mg[static_cast<std::size_t>(i)] * kM_S2PerMg;
    EXPECT_LT(std::abs(run.result.gyro_bias_rad_s[i] - g), 3 * run.result.gyro_bias_std_rad_s[i]);
    EXPECT_LT(std::abs(run.result.accel_bias_m_s2[i] - a), 3 * run.result.accel_bias_std_m_s2[i]);
  }
  // AND the JSON has the documented keys, with one entry per pose
  const nlohmann::json j = calibration_json(run);
  for (const char* key :
       {"accel_bias_m_s2", "gyro_bias_rad_s", "accel_bias_std_m_s2", "gyro_bias_std_rad_s", "poses",
        "accel_residual_rms_m_s2", "gyro_residual_rms_rad_s", "method"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["method"], "joint");
  EXPECT_EQ(j["poses"].size(), 12u);
  EXPECT_EQ(j["gyro_bias_rad_s"].size(), 3u);
  EXPECT_EQ(j["ok"], true);
  // AND the text report lists the poses and the biases in deg/h and mg
  const std::string text = calibration_text(run);
  EXPECT_NE(text.find("static poses: 12 found (need 6)"), std::string::npos) << text;
  EXPECT_NE(text.find("gyro bias   [deg/h]:"), std::string::npos) << text;
  EXPECT_NE(text.find("accel bias  [mg]:"), std::string::npos) << text;
}

TEST(CalibrationRun, TooFewPosesSaysFoundNeededAndWhyOthersWereRejected) {
  // GIVEN four good poses and two held too briefly
  hal::sim::SimConfig config;
  config.poses = hal::sim::calibration_poses_12(30.0, 3.0);
  config.poses.resize(6);
  config.poses[2].hold_s = 5.0;
  config.poses[4].hold_s = 4.0;
  hal::sim::SimSampleSource source(config);
  // WHEN calibrated
  const CalibrationRun run = run_calibration(source, {});
  // THEN refused: found 4, need 6, and the two short holds are named
  ASSERT_FALSE(run.result.ok);
  const std::string why = run.refusal();
  EXPECT_NE(why.find("found 4 static poses, need 6"), std::string::npos) << why;
  EXPECT_NE(why.find("2 still interval(s) shorter than the 10.0 s minimum pose"), std::string::npos)
      << why;
  EXPECT_EQ(calibration_json(run)["ok"], false);
  EXPECT_NE(calibration_text(run).find("calibration refused: found 4"), std::string::npos);
}

TEST(CalibrationRun, LevelPosesAreRefusedWithTheConditionNumber) {
  hal::sim::SimConfig config;
  config.poses = hal::sim::named_poses("level4", 30.0, 3.0);
  config.poses.push_back({45, 0, 0, 30, 3});
  config.poses.push_back({135, 0, 0, 30, 3});
  hal::sim::SimSampleSource source(config);
  const CalibrationRun run = run_calibration(source, {});
  ASSERT_FALSE(run.result.ok);
  EXPECT_EQ(run.poses.size(), 6u);
  EXPECT_NE(run.refusal().find("accelerometer calibration is not observable from these 6 poses: "
                               "condition number"),
            std::string::npos)
      << run.refusal();
}

}  // namespace
}  // namespace gyrocompass::tools
