#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "gyrocompass/estimator/static_aligner.hpp"

namespace gyrocompass::config {

/// Thrown by load_config()/validate(): the message names the file, the key, the bad value and
/// what is allowed, e.g. "config.yaml: position.latitude_deg = 95: must be in [-90, 90] deg".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Everything `gyrocompass run` and `align` need. Defaults are the embedded defaults.
struct Config {
  std::string sensor_id = "gyrocompass";  ///< key of every published sample; 1..64 chars [A-Za-z0-9_.-]
  std::string source = "sim://";          ///< IMU source URI (see hal/source_uri.hpp)
  double latitude_deg = 49.0;             ///< geodetic latitude [deg], [-89, 89]
  double height_m = 0.0;                  ///< height above WGS84 ellipsoid [m], [-12000, 20000]
  /// Averaging window, motion check and noise model. Noise in SI units (NoiseModel).
  estimator::AlignerConfig alignment;
  double heading_rate_hz = 10.0;          ///< Heading + Attitude publish rate [Hz], [0.1, 100]
  double health_rate_hz = 1.0;            ///< Health publish rate [Hz], [0.01, 10]
  std::uint32_t domain_id = 0;            ///< DDS domain, [0, 232]
};

/// Loads and validates a YAML file (schema in docs/configuration.md). Keys not given keep the
/// defaults of Config. Unknown keys, wrong types and out-of-range values throw ConfigError.
[[nodiscard]] Config load_config(const std::string& path);

/// Same, from YAML text; `origin` names the text in messages (a file name).
[[nodiscard]] Config parse_config(const std::string& yaml_text, const std::string& origin);

/// Range checks on a Config assembled in code or after CLI overrides; throws ConfigError naming
/// the key as it is spelled in YAML.
void validate(const Config& config);

/// The default configuration as commented YAML (what `gyrocompass config --print-default` shows,
/// and what docs/configuration.md lists).
[[nodiscard]] std::string default_config_yaml();

}  // namespace gyrocompass::config
