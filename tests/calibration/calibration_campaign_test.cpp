// The live calibration campaign (what `gyrocompass run` does after a "start_calibration"
// Command) on simulated multi-pose recordings: it asks the operator to hold and rotate, counts
// distinct poses only, ends by itself once the last pose was held long enough, and recovers
// the simulated biases.
#include "gyrocompass/estimator/calibration/calibration_campaign.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "calibration_support.hpp"

namespace gyrocompass::estimator {
namespace {

using caltest::kM_S2PerMg;
using caltest::kRadSPerDegH;

struct Outcome {
  bool ended = false;
  std::uint64_t samples_fed = 0;
  std::set<std::string> prompts;
};

Outcome feed(const hal::sim::SimConfig& sim, CalibrationCampaign& campaign) {
  hal::sim::SimSampleSource source(sim);
  Outcome out;
  hal::ImuSample sample;
  while (source.read(sample, std::chrono::milliseconds(1000)) == hal::ReadStatus::kSample) {
    ++out.samples_fed;
    out.prompts.insert(campaign.progress().prompt);
    if (campaign.add(caltest::to_measurement(sample))) {
      out.ended = true;
      break;
    }
  }
  return out;
}

bool any_starts_with(const std::set<std::string>& prompts, const std::string& prefix) {
  for (const std::string& p : prompts) {
    if (p.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

TEST(CalibrationCampaign, GivenTwelveHeldPosesThenItEndsAfterTheLastAndRecoversTheBiases) {
  // GIVEN a 12-pose recording (20 s holds, 4 s turns) with ~1 deg/h and ~2 mg biases
  hal::sim::SimConfig sim = caltest::twelve_pose_campaign(5);
  sim.poses = hal::sim::calibration_poses_12(20.0, 4.0);
  const EarthModel earth(sim.lat_deg, sim.height_m);
  CampaignConfig config;
  config.poses_required = 12;
  CalibrationCampaign campaign(config, earth);
  EXPECT_EQ(campaign.progress().state, CampaignState::kCollecting);
  EXPECT_EQ(campaign.progress().poses_required, 12U);

  // WHEN the samples are fed live
  const Outcome out = feed(sim, campaign);

  // THEN it ended by itself during the last hold (not at the end of the stream)
  ASSERT_TRUE(out.ended) << campaign.progress().prompt;
  const double total_s = hal::sim::schedule_duration_s(sim);
  const double ended_s = static_cast<double>(out.samples_fed) / sim.rate_hz;
  EXPECT_LT(ended_s, total_s - 1.0);
  EXPECT_GT(ended_s, total_s - 20.0 + 10.0);  // the last pose held at least min_pose_s
  ASSERT_EQ(campaign.progress().state, CampaignState::kSucceeded) << campaign.result().reason;
  EXPECT_EQ(campaign.progress().poses_collected, 12U);
  EXPECT_EQ(campaign.progress().prompt.rfind("calibrated from 12 poses", 0), 0U)
      << campaign.progress().prompt;
  // the operator was told to hold still and to rotate
  EXPECT_TRUE(any_starts_with(out.prompts, "hold still: ")) << *out.prompts.begin();
  EXPECT_TRUE(any_starts_with(out.prompts, "rotate to a new orientation (pose 11 of 12"));
  // the last pose is closed as soon as it was held long enough: no "rotate" for it
  EXPECT_FALSE(any_starts_with(out.prompts, "rotate to a new orientation (pose 12 of 12"));
  EXPECT_TRUE(any_starts_with(out.prompts, "hold still in a new orientation (11 of 12 poses"));

  // AND every bias is within 3 of its sigmas of the simulated truth
  const CalibrationResult& r = campaign.result();
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double gyro_truth = sim.gyro_bias_deg_h[k] * kRadSPerDegH;
    const double accel_truth = sim.accel_bias_mg[k] * kM_S2PerMg;
    EXPECT_GT(r.gyro_bias_std_rad_s[i], 0.0);
    EXPECT_LT(std::abs(r.gyro_bias_rad_s[i] - gyro_truth), 3.0 * r.gyro_bias_std_rad_s[i])
        << "gyro axis " << i;
    EXPECT_LT(std::abs(r.accel_bias_m_s2[i] - accel_truth), 3.0 * r.accel_bias_std_m_s2[i])
        << "accel axis " << i;
  }
  // AND samples after the end are ignored
  estimator::ImuMeasurement m;
  EXPECT_FALSE(campaign.add(m));
}

TEST(CalibrationCampaign, GivenPosesThatRepeatTheGravityDirectionThenTheyAreNotCounted) {
  // GIVEN four level poses at different headings: gravity always along body z
  hal::sim::SimConfig sim;
  sim.lat_deg = 49.0;
  sim.poses = hal::sim::named_poses("level4", 20.0, 4.0);
  CampaignConfig config;
  config.poses_required = 6;
  CalibrationCampaign campaign(config, EarthModel(sim.lat_deg, 0.0));
  // WHEN fed
  const Outcome out = feed(sim, campaign);
  // THEN one distinct pose is counted, the campaign goes on and says why
  EXPECT_FALSE(out.ended);
  EXPECT_EQ(campaign.progress().state, CampaignState::kCollecting);
  EXPECT_EQ(campaign.progress().poses_collected, 1U);
  EXPECT_TRUE(any_starts_with(
      out.prompts, "rotate to a new orientation: the last one repeated an earlier pose (1 of 6"));
}

TEST(CalibrationCampaign, GivenTooFewOrTooManyPosesRequiredThenConstructionThrows) {
  const EarthModel earth(49.0, 0.0);
  CampaignConfig config;
  config.poses_required = 5;
  EXPECT_THROW(CalibrationCampaign(config, earth), std::invalid_argument);
  config.poses_required = 101;
  EXPECT_THROW(CalibrationCampaign(config, earth), std::invalid_argument);
  config.poses_required = 11;  // the 9-parameter model needs 12
  config.calibration.accel_model = AccelModel::kScaleMisalignment;
  EXPECT_THROW(CalibrationCampaign(config, earth), std::invalid_argument);
}

}  // namespace
}  // namespace gyrocompass::estimator
