#pragma once

#include <string>

#include "gyrocompass/config/config.hpp"

namespace gyrocompass::component {

/// The Domain/Security element for CYCLONEDDS_URI from config security.* (docs/security.md):
/// Authentication (IdentityCA, IdentityCertificate, PrivateKey), AccessControl (PermissionsCA,
/// Governance, Permissions) as file: URIs; the Cyclone plugins load by their default names
/// (dds_security_auth, dds_security_ac, dds_security_crypto, shipped by libddsc0debian).
/// One "<CycloneDDS>...</CycloneDDS>" element without commas (Cyclone splits the variable at
/// commas).
/// @throws config::ConfigError naming the key when a file is not given, does not exist, or its
///         path holds a character the XML element cannot carry (',', '<', '>', '&').
[[nodiscard]] std::string security_fragment(const config::SecurityConfig& security);

/// When security.enabled: appends security_fragment() to CYCLONEDDS_URI, so that every
/// participant of this process runs with DDS Security. No-op otherwise. Must run before the
/// first participant is created (Cyclone reads the variable once, when the domain is made).
/// @throws config::ConfigError as above, std::runtime_error if setenv fails.
void select_dds_security(const config::SecurityConfig& security);

}  // namespace gyrocompass::component
