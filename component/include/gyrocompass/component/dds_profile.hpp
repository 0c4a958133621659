#pragma once

#include <string>
#include <string_view>

#include "gyrocompass/config/config.hpp"

namespace gyrocompass::component {

/// The shipped tether profile (packaging/cyclonedds-tether.xml), embedded at build time.
[[nodiscard]] std::string_view tether_profile_xml() noexcept;

/// The tether profile as one CYCLONEDDS_URI element: comments removed (Cyclone splits the
/// variable at commas) and whitespace between tags dropped.
[[nodiscard]] std::string tether_profile_fragment();

/// The CYCLONEDDS_URI value for `profile` given the current value `current` (may be empty):
/// "default" -> `current`; "tether" -> the tether fragment followed by `current`, so that
/// settings in `current` override the profile's.
/// @throws std::invalid_argument naming the profile and the allowed ones.
[[nodiscard]] std::string cyclonedds_uri_for(std::string_view profile, std::string_view current);

/// Sets CYCLONEDDS_URI for `profile` (config dds.profile). Must run before the first participant
/// of the process is created: Cyclone reads the variable once, when the domain is made.
/// @throws std::invalid_argument for an unknown profile, std::runtime_error if setenv fails.
void select_dds_profile(std::string_view profile);

/// Publish rates of the tether topic set [Hz]: Heading stays at its configured rate (10 Hz by
/// default); Attitude and Health are slowed so that the default set plus discovery stays within a
/// third of 100 kbit/s (docs/tether.md).
inline constexpr double kTetherAttitudeRateHz = 1.0;
inline constexpr double kTetherHealthRateHz = 0.2;

/// With dds.profile "tether": Attitude at kTetherAttitudeRateHz where publish.attitude_rate_hz
/// is still its default (0 = with every Heading), Health at kTetherHealthRateHz where
/// publish.health_rate_hz is still its default (1 Hz). Rates set to anything else are kept.
/// Returns true if a rate was changed. Other profiles: no change.
bool apply_tether_rates(config::Config& config) noexcept;

}  // namespace gyrocompass::component
