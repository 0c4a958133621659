#include "gyrocompass/hal/sim/sim_options.hpp"

#include <array>
#include <vector>

#include "gyrocompass/hal/option_values.hpp"
#include "gyrocompass/hal/sim/increment_generator.hpp"
#include "gyrocompass/hal/sim/trajectory_options.hpp"
#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::hal::sim {
namespace {

constexpr std::array<std::string_view, 16> kStaticKeys{
    "heading",    "pitch", "roll",     "lat",  "height", "arw",   "accel_noise",  "gyro_bias",
    "accel_bias", "seed",  "duration", "rate", "rotfmt", "speed", "gyro_quantum", "accel_quantum"};
// Coloured noise (ImuErrorModel's levels and correlation time).
constexpr std::array<std::string_view, 4> kColouredKeys{"gyro_rrw", "gyro_bias_instability",
                                                        "accel_bias_instability", "bias_tau"};

const std::vector<std::string_view>& all_keys() {
  static const std::vector<std::string_view> keys = [] {
    std::vector<std::string_view> k(kStaticKeys.begin(), kStaticKeys.end());
    k.insert(k.end(), kColouredKeys.begin(), kColouredKeys.end());
    for (const std::string_view key : trajectory_option_keys()) k.push_back(key);
    return k;
  }();
  return keys;
}

}  // namespace

std::span<const std::string_view> sim_option_keys() noexcept { return all_keys(); }

SimConfig sim_config_from_options(const std::map<std::string, std::string>& options) {
  check_option_keys("sim", options, all_keys());
  SimConfig config;
  // A trajectory file first: its base attitude is the default of heading/pitch/roll below,
  // and the sway/turn/... options modify it.
  if (const auto it = options.find("trajectory"); it != options.end()) {
    config.trajectory = load_trajectory_yaml(it->second);
    config.heading_deg = config.trajectory.heading_deg;
    config.pitch_deg = config.trajectory.pitch_deg;
    config.roll_deg = config.trajectory.roll_deg;
  }
  const auto number = [&](std::string_view key, double& field, const NumberRange& range) {
    if (const auto it = options.find(std::string(key)); it != options.end()) {
      field = parse_number_option(key, it->second, range);
    }
  };
  number("heading", config.heading_deg, kHeadingRange);
  number("pitch", config.pitch_deg, kPitchRange);
  number("roll", config.roll_deg, kRollRange);
  number("lat", config.lat_deg, kLatitudeRange);
  number("height", config.height_m, kHeightRange);
  number("arw", config.arw_deg_sqrt_h, kArwRange);
  number("accel_noise", config.accel_noise_mg_sqrt_hz, kAccelNoiseRange);
  number("duration", config.duration_s, kDurationRange);
  number("rate", config.rate_hz, kRateRange);
  number("gyro_quantum", config.gyro_quantum_rad, kGyroQuantumRange);
  number("accel_quantum", config.accel_quantum_m_s, kAccelQuantumRange);
  number("gyro_rrw", config.gyro_rrw_deg_h_sqrt_h, kGyroRrwRange);
  number("gyro_bias_instability", config.gyro_bias_instability_deg_h, kGyroBiasInstabilityRange);
  number("accel_bias_instability", config.accel_bias_instability_mg, kAccelBiasInstabilityRange);
  number("bias_tau", config.bias_correlation_time_s, kCorrelationTimeRange);
  apply_trajectory_options(options, config.heading_deg, config.trajectory);
  if (const auto it = options.find("gyro_bias"); it != options.end()) {
    config.gyro_bias_deg_h = parse_vector3_option("gyro_bias", it->second, kGyroBiasRange);
  }
  if (const auto it = options.find("accel_bias"); it != options.end()) {
    config.accel_bias_mg = parse_vector3_option("accel_bias", it->second, kAccelBiasRange);
  }
  if (const auto it = options.find("seed"); it != options.end()) {
    config.seed = parse_unsigned_option("seed", it->second);
  }
  if (const auto it = options.find("rotfmt"); it != options.end()) {
    config.rotation = parse_rotation_format(it->second, "rotfmt");
  }
  if (const auto it = options.find("speed"); it != options.end()) {
    config.speed = parse_playback_speed(it->second, "speed");
  }
  if (config.duration_s > 0.0 && frame_limit(config) == 0) {
    throw SourceError("invalid value '" + options.at("duration") +
                      "' for option 'duration': shorter than one frame at the data rate "
                      "(use 0 for unlimited)");
  }
  validate(config);
  return config;
}

SimConfig sim_config_from_uri(const SourceUri& uri) {
  if (uri.scheme != "sim") {
    throw SourceError("sim_config_from_uri: scheme '" + uri.scheme + "' is not 'sim'");
  }
  if (!uri.path.empty()) {
    throw SourceError("sim:// takes no path, got '" + uri.path +
                      "' (put settings in the query, e.g. sim://?heading=45)");
  }
  return sim_config_from_options(uri.options);
}

}  // namespace gyrocompass::hal::sim
