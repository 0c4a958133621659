#include "gyrocompass/hal/sim/sim_config.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "gyrocompass/hal/sim/increment_generator.hpp"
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
  for (std::size_t i = 0; i < config.poses.size(); ++i) {
    const SimPose& pose = config.poses[i];
    const std::string at = "poses[" + std::to_string(i) + "].";
    check((at + "heading_deg").c_str(), pose.heading_deg, kHeadingRange);
    check((at + "pitch_deg").c_str(), pose.pitch_deg, kPitchRange);
    check((at + "roll_deg").c_str(), pose.roll_deg, kRollRange);
    check((at + "hold_s").c_str(), pose.hold_s, kHoldRange);
    check((at + "transition_s").c_str(), pose.transition_s, kTransitionRange);
  }
  check("gyro_quantum_rad", config.gyro_quantum_rad, kGyroQuantumRange);
  check("accel_quantum_m_s", config.accel_quantum_m_s, kAccelQuantumRange);
  check("gyro_rrw_deg_h_sqrt_h", config.gyro_rrw_deg_h_sqrt_h, kGyroRrwRange);
  check("gyro_bias_instability_deg_h", config.gyro_bias_instability_deg_h,
        kGyroBiasInstabilityRange);
  check("accel_bias_instability_mg", config.accel_bias_instability_mg, kAccelBiasInstabilityRange);
  check("bias_correlation_time_s", config.bias_correlation_time_s, kCorrelationTimeRange);
  validate(effective_trajectory(config));
  if (!config.poses.empty() && has_coloured_noise(config)) {
    std::string set;
    const auto add = [&set](const char* field, double value) {
      if (!(value > 0.0)) return;
      set += (set.empty() ? "" : ", ") + std::string(field) + " = " + number(value);
    };
    add("gyro_rrw_deg_h_sqrt_h", config.gyro_rrw_deg_h_sqrt_h);
    add("gyro_bias_instability_deg_h", config.gyro_bias_instability_deg_h);
    add("accel_bias_instability_mg", config.accel_bias_instability_mg);
    throw SourceError("invalid simulator settings: coloured noise (" + set +
                      ") cannot be combined with poses: a multi-pose recording is drawn from the "
                      "pose means with white noise only; set the coloured levels to 0 or "
                      "simulate each pose as a recording of its own");
  }
  if (!config.poses.empty() && uses_increments(config)) {
    throw SourceError(
        "invalid simulator settings: a moving trajectory (sway, maneuvers, translation) or a "
        "quantum cannot be combined with poses");
  }
  if (config.speed.paced && !(config.speed.factor > 0.0 && std::isfinite(config.speed.factor))) {
    throw SourceError("invalid simulator setting speed factor = " + number(config.speed.factor) +
                      ": expected a factor > 0");
  }
  if (schedule_duration_s(config) > 0.0 && frame_limit(config) == 0) {
    throw SourceError("invalid simulator setting duration_s = " + number(config.duration_s) +
                      ": shorter than one frame at " + number(config.rate_hz) +
                      " Hz (use 0 for unlimited)");
  }
}

Trajectory effective_trajectory(const SimConfig& config) {
  Trajectory trajectory = config.trajectory;
  trajectory.heading_deg = config.heading_deg;
  trajectory.pitch_deg = config.pitch_deg;
  trajectory.roll_deg = config.roll_deg;
  return trajectory;
}

bool uses_increments(const SimConfig& config) noexcept {
  return !config.trajectory.is_static() || config.gyro_quantum_rad > 0.0 ||
         config.accel_quantum_m_s > 0.0 || has_coloured_noise(config);
}

bool has_coloured_noise(const SimConfig& config) noexcept {
  return config.gyro_rrw_deg_h_sqrt_h > 0.0 || config.gyro_bias_instability_deg_h > 0.0 ||
         config.accel_bias_instability_mg > 0.0;
}

ImuErrorModel imu_error_model(const SimConfig& config) {
  ImuErrorModel errors;
  errors.arw_deg_sqrt_h = config.arw_deg_sqrt_h;
  errors.accel_noise_mg_sqrt_hz = config.accel_noise_mg_sqrt_hz;
  errors.gyro_bias_deg_h = config.gyro_bias_deg_h;
  errors.accel_bias_mg = config.accel_bias_mg;
  errors.gyro_quantum_rad = config.gyro_quantum_rad;
  errors.accel_quantum_m_s = config.accel_quantum_m_s;
  errors.seed = config.seed;
  errors.gyro_rrw_deg_h_sqrt_h = config.gyro_rrw_deg_h_sqrt_h;
  errors.gyro_bias_instability_deg_h = config.gyro_bias_instability_deg_h;
  errors.accel_bias_instability_mg = config.accel_bias_instability_mg;
  errors.bias_correlation_time_s = config.bias_correlation_time_s;
  return errors;
}

double schedule_duration_s(const SimConfig& config) noexcept {
  if (config.poses.empty()) return config.duration_s;
  double total_s = 0.0;
  for (std::size_t i = 0; i < config.poses.size(); ++i) {
    total_s += config.poses[i].hold_s + (i > 0 ? config.poses[i].transition_s : 0.0);
  }
  return total_s;
}

std::uint64_t frame_limit(const SimConfig& config) noexcept {
  const double duration_s = schedule_duration_s(config);
  if (!(duration_s > 0.0) || !(config.rate_hz > 0.0)) return 0;
  return static_cast<std::uint64_t>(std::llround(duration_s * config.rate_hz));
}

}  // namespace gyrocompass::hal::sim
