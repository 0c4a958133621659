// The inputs/campaign block of Health: filled from InputHealth, and printed by `echo`.

#include "gyrocompass/component/input_health.hpp"

#include <gtest/gtest.h>

#include <string>

#include "gyrocompass/component/message_json.hpp"

namespace gyrocompass::component {
namespace {

TEST(InputHealth, GivenCountersAndACampaignThenHealthAndItsJsonCarryThem) {
  const std::string rejection = "Position rejected: height_m = 30000: out of range";
  const std::string prompt = "hold still: 7 s more in this orientation (pose 3 of 12)";
  const std::string north = "turn 180 deg to the right, then hold still";
  const InputHealth in{.commands_accepted = 4,
                       .commands_rejected = 2,
                       .positions_accepted = 9,
                       .positions_rejected = 1,
                       .last_rejection = &rejection,
                       .latitude_deg = -20.5,
                       .height_m = 12.0,
                       .campaign_state = estimator::CampaignState::kCollecting,
                       .poses_collected = 2,
                       .poses_required = 12,
                       .campaign_prompt = &prompt,
                       .alignment_method = "filter",
                       .north_finding = &north,
                       .north_finding_progress = 0.25};
  gyrocompass_Health msg{};
  fill_input_health(msg, in);
  EXPECT_EQ(msg.commands_accepted, 4U);
  EXPECT_EQ(msg.commands_rejected, 2U);
  EXPECT_EQ(msg.positions_accepted, 9U);
  EXPECT_EQ(msg.positions_rejected, 1U);
  EXPECT_EQ(std::string(msg.last_input_rejection), rejection);
  EXPECT_EQ(msg.position_latitude_deg, -20.5);
  EXPECT_EQ(msg.campaign_state, gyrocompass_CAMPAIGN_COLLECTING);
  EXPECT_EQ(std::string(msg.campaign_prompt), prompt);

  const nlohmann::json j = to_json(msg);
  EXPECT_EQ(j.at("campaign_state"), "CAMPAIGN_COLLECTING");
  EXPECT_EQ(j.at("poses_collected"), 2);
  EXPECT_EQ(j.at("poses_required"), 12);
  EXPECT_EQ(j.at("campaign_prompt"), prompt);
  EXPECT_EQ(j.at("positions_rejected"), 1);
  EXPECT_EQ(j.at("last_input_rejection"), rejection);
  EXPECT_EQ(j.at("alignment_method"), "filter");
  EXPECT_EQ(j.at("north_finding"), north);
  EXPECT_EQ(j.at("north_finding_progress"), 0.25);
}

TEST(InputHealth, GivenNoStringsThenTheFieldsAreEmptyNotNull) {
  gyrocompass_Health msg{};
  fill_input_health(msg, InputHealth{});
  ASSERT_NE(msg.last_input_rejection, nullptr);
  ASSERT_NE(msg.campaign_prompt, nullptr);
  EXPECT_EQ(std::string(msg.campaign_prompt), "");
  ASSERT_NE(msg.north_finding, nullptr);
  ASSERT_NE(msg.alignment_method, nullptr);
  EXPECT_EQ(std::string(msg.north_finding), "");
  EXPECT_EQ(msg.campaign_state, gyrocompass_CAMPAIGN_IDLE);
  EXPECT_STREQ(campaign_state_name(gyrocompass_CAMPAIGN_FAILED), "CAMPAIGN_FAILED");
}

}  // namespace
}  // namespace gyrocompass::component
