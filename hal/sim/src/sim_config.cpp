#include "gyrocompass/hal/sim/sim_config.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::hal::sim {
namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

void check(const char* field, double value, const NumberRange& range) {
  if (!range.contains(value)) {
    throw SourceError("invalid simulator setting " + std::string(field) + " = " + number(value) +
                      ": expected " + to_string(range));
  }
}

}  // namespace

void validate(const SimConfig& config) {
  check("heading_deg", config.heading_deg, kHeadingRange);
  check("pitch_deg", config.pitch_deg, kPitchRange);
  check("roll_deg", config.roll_deg, kRollRange);
  check("lat_deg", config.lat_deg, kLatitudeRange);
  check("height_m", config.height_m, kHeightRange);
  check("arw_deg_sqrt_h", config.arw_deg_sqrt_h, kArwRange);
  check("accel_noise_mg_sqrt_hz", config.accel_noise_mg_sqrt_hz, kAccelNoiseRange);
  for (const double bias : config.gyro_bias_deg_h) check("gyro_bias_deg_h", bias, kGyroBiasRange);
  for (const double bias : config.accel_bias_mg) check("accel_bias_mg", bias, kAccelBiasRange);
  check("duration_s", config.duration_s, kDurationRange);
  check("rate_hz", config.rate_hz, kRateRange);
  check("temperature_c", config.temperature_c, kTemperatureRange);
  if (config.speed.paced && !(config.speed.factor > 0.0 && std::isfinite(config.speed.factor))) {
    throw SourceError("invalid simulator setting speed factor = " + number(config.speed.factor) +
                      ": expected a factor > 0");
  }
  if (config.duration_s > 0.0 && frame_limit(config) == 0) {
    throw SourceError("invalid simulator setting duration_s = " + number(config.duration_s) +
                      ": shorter than one frame at " + number(config.rate_hz) +
                      " Hz (use 0 for unlimited)");
  }
}

std::uint64_t frame_limit(const SimConfig& config) noexcept {
  if (!(config.duration_s > 0.0) || !(config.rate_hz > 0.0)) return 0;
  return static_cast<std::uint64_t>(std::llround(config.duration_s * config.rate_hz));
}

}  // namespace gyrocompass::hal::sim
