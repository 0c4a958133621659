// The landmark-bearing campaign (paper section III.B) on the shipped simulated example: six
// landmarks, three bearings each, recordings generated at test time. Ground truth against
// GeographicLib azimuths computed here; the unknown tube misalignment drops out; calibration
// shrinks the pair deviations.
#include "gyrocompass/tools/bearing_campaign.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <GeographicLib/Geodesic.hpp>
#include <cmath>
#include <fstream>
#include <numbers>

#include "gyrocompass/hal/open_source.hpp"
#include "gyrocompass/tools/calibration_run.hpp"
#include "temp_dir.hpp"

namespace gyrocompass::tools {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const std::string kSpec = std::string(GYROCOMPASS_TEST_DATA_DIR) + "/example_campaign_spec.csv";

TEST(BearingCampaign, SimulatedExampleEvaluatesAsThePaperDoes) {
  // GIVEN the example campaign simulated with a 1.5 deg tube misalignment, biases of about
  // 1 deg/h and 2 mg, and a 12-pose calibration recording with the same biases
  accuracy_test::TempDir dir("bearing");
  CampaignSimulation sim;
  sim.tube_misalignment_deg = 1.5;
  sim.calibration_hold_s = 40.0;
  const SimulatedCampaign files = simulate_campaign(kSpec, dir.file("campaign"), sim);
  ASSERT_EQ(files.recordings, 18u);

  // WHEN evaluated without calibration
  const BearingCampaignResult raw = evaluate_campaign(files.campaign_csv, {});
  ASSERT_EQ(raw.recordings.size(), 18u);
  // THEN every ground truth is GeographicLib's azimuth from the observer to the landmark
  for (const auto& r : raw.recordings) {
    double s12 = 0.0;
    double azi1 = 0.0;
    double azi2 = 0.0;
    GeographicLib::Geodesic::WGS84().Inverse(
        r.row.observer.latitude_deg, r.row.observer.longitude_deg, r.row.landmark.latitude_deg,
        r.row.landmark.longitude_deg, s12, azi1, azi2);
    EXPECT_NEAR(std::remainder(r.truth_rad - azi1 * kDeg, 2 * std::numbers::pi), 0.0, 1e-12);
    EXPECT_NEAR(r.distance_m, s12, 1e-6);
    EXPECT_GT(r.distance_m, 1000.0);
    EXPECT_EQ(r.state, estimator::AlignmentState::kAligned);
  }
  // AND the pairs are all pairs across landmarks: 18 * 17 / 2 - 6 * 3 = 135
  EXPECT_EQ(raw.evaluation.pairs.size(), 135u);

  // WHEN calibrated from the campaign's calibration recording, then evaluated again
  const auto cal_source = hal::open_source("file://" + files.calibration_kvh);
  CalibrationRunOptions cal_options;
  cal_options.latitude_deg = 49.013;
  const CalibrationRun cal = run_calibration(*cal_source, cal_options);
  ASSERT_TRUE(cal.result.ok) << cal.refusal();
  BearingCampaignOptions calibrated;
  calibrated.calibration = calibration_file_from(cal.result, cal.source_description, 49.013, 0.0);
  const BearingCampaignResult fixed = evaluate_campaign(files.campaign_csv, calibrated);
  std::printf(
      "mean absolute pair deviation: uncalibrated %.3f deg, calibrated %.3f deg; "
      "offset %.3f / %.3f deg\n",
      raw.evaluation.mean_abs_deviation_rad / kDeg, fixed.evaluation.mean_abs_deviation_rad / kDeg,
      raw.evaluation.offset_rad / kDeg, fixed.evaluation.offset_rad / kDeg);
  // THEN calibrated, the deviations are at the 30 s noise level (floor 0.76 deg per bearing,
  // E|e_i - e_j| = 1.13 sigma) and well below the uncalibrated ones
  EXPECT_LT(fixed.evaluation.mean_abs_deviation_rad, 1.3 * kDeg);
  EXPECT_GT(raw.evaluation.mean_abs_deviation_rad, 2.0 * fixed.evaluation.mean_abs_deviation_rad);
  // AND the common offset is the tube misalignment (the evaluation assumed R_bt = I)
  EXPECT_NEAR(fixed.evaluation.offset_rad / kDeg, -1.5, 0.6);

  // WHEN the true mount is given as R_bt, the offset vanishes; the pair deviations do not change
  BearingCampaignOptions mounted = calibrated;
  mounted.R_bt = Eigen::AngleAxisd(1.5 * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const BearingCampaignResult exact = evaluate_campaign(files.campaign_csv, mounted);
  EXPECT_NEAR(exact.evaluation.offset_rad / kDeg, 0.0, 0.6);
  EXPECT_NEAR(exact.evaluation.mean_abs_deviation_rad, fixed.evaluation.mean_abs_deviation_rad,
              0.02 * kDeg);
  // AND the JSON has per-pair and mean deviations
  const nlohmann::json j = campaign_json(fixed);
  EXPECT_EQ(j["pairs"].size(), 135u);
  EXPECT_TRUE(j.contains("mean_abs_deviation_deg"));
  EXPECT_NE(campaign_text(fixed, true).find("135 pairs of bearings to different landmarks"),
            std::string::npos);
}

TEST(BearingCampaign, MalformedCsvNamesLineAndColumn) {
  accuracy_test::TempDir dir("badcsv");
  {
    std::ofstream f(dir.file("c.csv"));
    f << "recording,observer_lat_deg,observer_lon_deg,landmark_lat_deg,landmark_lon_deg\n"
         "a.kvh,49,8,49.1,8\n"
         "b.kvh,49,8,north,8\n";
  }
  try {
    (void)read_campaign_csv(dir.file("c.csv"));
    FAIL();
  } catch (const CampaignError& e) {
    EXPECT_NE(std::string(e.what()).find("c.csv:3: landmark_lat_deg = 'north': expected a number"),
              std::string::npos)
        << e.what();
  }
  {
    std::ofstream f(dir.file("d.csv"));
    f << "recording,observer_lat_deg,landmark_lat_deg\n";
  }
  EXPECT_THROW((void)read_campaign_csv(dir.file("d.csv")), CampaignError);
}

}  // namespace
}  // namespace gyrocompass::tools
