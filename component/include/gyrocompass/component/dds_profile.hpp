#pragma once

#include <string>
#include <string_view>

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

}  // namespace gyrocompass::component
