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
/// default -> `current`; tether -> the tether fragment followed by `current`, so that
/// settings in `current` override the profile's.
[[nodiscard]] std::string cyclonedds_uri_for(config::DdsProfile profile, std::string_view current);
/// The same for the profile's name ("default", "tether").
/// @throws std::invalid_argument naming the profile and the allowed ones.
[[nodiscard]] std::string cyclonedds_uri_for(std::string_view profile, std::string_view current);

/// Sets CYCLONEDDS_URI for `profile` (config dds.profile). Must run before the first participant
/// of the process is created: Cyclone reads the variable once, when the domain is made.
/// @throws std::runtime_error if setenv fails.
void select_dds_profile(config::DdsProfile profile);
/// The same for the profile's name. @throws std::invalid_argument for an unknown profile.
void select_dds_profile(std::string_view profile);

/// Cyclone DDS sizing of `gyrocompass run` as one CYCLONEDDS_URI element:
/// - Sizing/ReceiveBufferSize kReceiveBufferKiB (Cyclone's default is 1 MiB). Cyclone carves each
///   received message out of a receive buffer and moves to a fresh buffer only when one is used
///   up; with the default size and the few hundred bytes per second that readers'
///   acknowledgements bring, the pages of one buffer are touched for the first time over about
///   an hour, which showed as a steady RSS growth of ~1 MB/h (issue 15). A small buffer is used
///   up and recycled in minutes, so the RSS is flat after a short warm-up. The chunk size (the
///   largest datagram, 128 KiB) is unchanged.
/// - Internal/MaxSampleSize kMaxSampleKiB: larger samples are dropped by Cyclone on arrival (with
///   a warning in its log), before they are reassembled and deserialised. The largest sample
///   `run` writes (Health) is ~2 KB and its inputs (Command, Position) are a few hundred bytes;
///   a foreign writer sending megabyte strings costs the transport only.
inline constexpr int kReceiveBufferKiB = 160;
inline constexpr int kMaxSampleKiB = 64;
[[nodiscard]] std::string run_sizing_fragment();

/// `current` (a CYCLONEDDS_URI value, may be empty) with run_sizing_fragment() in front, so
/// that the same settings in `current` (or a profile) still win.
[[nodiscard]] std::string with_run_sizing(std::string_view current);

/// Puts run_sizing_fragment() in front of CYCLONEDDS_URI; like select_dds_profile, before the
/// first participant. @throws std::runtime_error if setenv fails.
void select_run_sizing();

/// Publish rates of the tether topic set [Hz]: Heading stays at its configured rate (10 Hz by
/// default); Attitude and Health are slowed so that the default set plus discovery stays within a
/// third of 100 kbit/s (docs/tether.md).
inline constexpr double kTetherAttitudeRateHz = 1.0;
inline constexpr double kTetherHealthRateHz = 0.2;
/// Navigation (velocity and position while DVL-aided, ~300 B a sample) at 1 Hz: 2.4 kbit/s.
inline constexpr double kTetherNavigationRateHz = 1.0;

/// With dds.profile tether: Attitude at kTetherAttitudeRateHz where publish.attitude_rate_hz
/// is still its default (0 = with every Heading), Health at kTetherHealthRateHz where
/// publish.health_rate_hz is still its default (1 Hz), Navigation at kTetherNavigationRateHz
/// where publish.navigation_rate_hz is still its default (10 Hz). Rates set to anything else
/// are kept.
/// Returns true if a rate was changed. Other profiles: no change.
bool apply_tether_rates(config::Config& config) noexcept;

}  // namespace gyrocompass::component
