#include "gyrocompass/component/input_health.hpp"

namespace gyrocompass::component {

namespace {
char* text(const std::string* s) noexcept {
  static char empty[] = "";
  return s == nullptr ? empty : const_cast<char*>(s->c_str());  // Cyclone only reads strings
}
}  // namespace

gyrocompass_CampaignState to_idl_campaign_state(estimator::CampaignState s) noexcept {
  switch (s) {
    case estimator::CampaignState::kIdle:
      return gyrocompass_CAMPAIGN_IDLE;
    case estimator::CampaignState::kCollecting:
      return gyrocompass_CAMPAIGN_COLLECTING;
    case estimator::CampaignState::kSucceeded:
      return gyrocompass_CAMPAIGN_SUCCEEDED;
    case estimator::CampaignState::kFailed:
      return gyrocompass_CAMPAIGN_FAILED;
  }
  return gyrocompass_CAMPAIGN_IDLE;
}

const char* campaign_state_name(gyrocompass_CampaignState s) noexcept {
  switch (s) {
    case gyrocompass_CAMPAIGN_IDLE:
      return "CAMPAIGN_IDLE";
    case gyrocompass_CAMPAIGN_COLLECTING:
      return "CAMPAIGN_COLLECTING";
    case gyrocompass_CAMPAIGN_SUCCEEDED:
      return "CAMPAIGN_SUCCEEDED";
    case gyrocompass_CAMPAIGN_FAILED:
      return "CAMPAIGN_FAILED";
  }
  return "?";
}

void fill_input_health(gyrocompass_Health& msg, const InputHealth& in) noexcept {
  msg.commands_accepted = in.commands_accepted;
  msg.commands_rejected = in.commands_rejected;
  msg.positions_accepted = in.positions_accepted;
  msg.positions_rejected = in.positions_rejected;
  msg.last_input_rejection = text(in.last_rejection);
  msg.position_latitude_deg = in.latitude_deg;
  msg.position_height_m = in.height_m;
  msg.campaign_state = to_idl_campaign_state(in.campaign_state);
  msg.poses_collected = in.poses_collected;
  msg.poses_required = in.poses_required;
  msg.campaign_prompt = text(in.campaign_prompt);
  msg.alignment_method =
      const_cast<char*>(in.alignment_method == nullptr ? "" : in.alignment_method);
  msg.north_finding = text(in.north_finding);
  msg.north_finding_progress = in.north_finding_progress;
  msg.velocities_accepted = in.velocities_accepted;
  msg.velocities_rejected = in.velocities_rejected;
  msg.velocities_used = in.velocity_filter.used;
  msg.velocities_gated = in.velocity_filter.rejected;
  msg.velocities_invalid = in.velocity_filter.invalid;
  msg.velocities_stale = in.velocity_filter.stale;
  msg.depths_accepted = in.depths_accepted;
  msg.depths_rejected = in.depths_rejected;
  msg.depths_used = in.depth_filter.used;
  msg.depths_gated = in.depth_filter.rejected;
  msg.depths_invalid = in.depth_filter.invalid;
  msg.depths_stale = in.depth_filter.stale;
}

}  // namespace gyrocompass::component
