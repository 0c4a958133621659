#pragma once

// The keys of the configuration that take one of a few words, as enums: Config holds these, the
// schema (src/schema_table.cpp) converts the YAML text to and from them, and each text is
// written once there. No Eigen or estimator header: the DDS layer includes this alone.

#include <cstdint>
#include <optional>
#include <string_view>

namespace gyrocompass::config {

/// dds.profile: the DDS transport profile (docs/tether.md).
enum class DdsProfile : std::uint8_t {
  kDefault,  ///< "default": CYCLONEDDS_URI as given
  kTether,   ///< "tether": the shipped tether profile (packaging/cyclonedds-tether.xml) first
};

/// dds.ownership: OWNERSHIP of Heading and Attitude. Readers must use the same kind.
enum class Ownership : std::uint8_t {
  kShared,     ///< "shared": every writer of an instance is delivered (DDS default, ROS 2)
  kExclusive,  ///< "exclusive": redundant gyrocompasses, readers get the strongest live writer
};

/// nmea.when_not_aligned: what the NMEA output sends before ALIGNED (docs/nmea.md).
enum class NmeaNotAligned : std::uint8_t {
  kInvalid,  ///< "invalid": HDT with an empty heading field
  kSilent,   ///< "silent": no HDT (and PHTRO without attitude left out)
};

/// The YAML text of a value ("default", "exclusive", "silent", ...).
[[nodiscard]] std::string_view to_string(DdsProfile profile) noexcept;
[[nodiscard]] std::string_view to_string(Ownership ownership) noexcept;
[[nodiscard]] std::string_view to_string(NmeaNotAligned policy) noexcept;

/// The value of a YAML text, exactly as to_string() writes it; nullopt for any other text.
[[nodiscard]] std::optional<DdsProfile> parse_dds_profile(std::string_view text) noexcept;
[[nodiscard]] std::optional<Ownership> parse_ownership(std::string_view text) noexcept;
[[nodiscard]] std::optional<NmeaNotAligned> parse_nmea_not_aligned(std::string_view text) noexcept;

}  // namespace gyrocompass::config
