#pragma once

#include <gyrocompass.h>

#include <cstdint>
#include <string>

#include "gyrocompass/estimator/aiding.hpp"
#include "gyrocompass/estimator/calibration/calibration_campaign.hpp"

namespace gyrocompass::component {

/// What Health reports about the inputs and the campaign.
struct InputHealth {
  std::uint64_t commands_accepted = 0;
  std::uint64_t commands_rejected = 0;
  std::uint64_t positions_accepted = 0;
  std::uint64_t positions_rejected = 0;
  const std::string* last_rejection = nullptr;  ///< never null once an InputController exists
  double latitude_deg = 0.0;                    ///< position in use
  double height_m = 0.0;
  estimator::CampaignState campaign_state = estimator::CampaignState::kIdle;
  std::uint32_t poses_collected = 0;
  std::uint32_t poses_required = 0;
  const std::string* campaign_prompt = nullptr;  ///< never null once an InputController exists
  const char* alignment_method = nullptr;        ///< "triad" / "filter"; null becomes ""
  /// The north-finding prompt ("" when no procedure was started) and its progress [0, 1].
  const std::string* north_finding = nullptr;
  double north_finding_progress = 0.0;
  /// Aiding inputs: the component's validation, and the filter's counters (zeros for triad).
  std::uint64_t velocities_accepted = 0;
  std::uint64_t velocities_rejected = 0;
  std::uint64_t depths_accepted = 0;
  std::uint64_t depths_rejected = 0;
  estimator::AidingCounters velocity_filter{};
  estimator::AidingCounters depth_filter{};
};

/// The IDL value of a campaign state.
[[nodiscard]] gyrocompass_CampaignState to_idl_campaign_state(estimator::CampaignState s) noexcept;

/// "CAMPAIGN_IDLE", ... (the IDL enumerator names), "?" for a value out of range.
[[nodiscard]] const char* campaign_state_name(gyrocompass_CampaignState s) noexcept;

/// Fills the inputs/campaign block of a Health sample (it points into the strings of `in`);
/// null strings become "".
void fill_input_health(gyrocompass_Health& msg, const InputHealth& in) noexcept;

}  // namespace gyrocompass::component
