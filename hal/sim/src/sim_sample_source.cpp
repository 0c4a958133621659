#include "gyrocompass/hal/sim/sim_sample_source.hpp"

#include <cmath>
#include <cstdio>

#include "gyrocompass/hal/rotation_format.hpp"
#include "gyrocompass/hal/standard_gravity.hpp"

namespace gyrocompass::hal::sim {
namespace {

constexpr double kNanosecondsPerSecond = 1e9;
constexpr std::uint64_t kSequenceModulus = 128;

}  // namespace

SimSampleSource::SimSampleSource(const SimConfig& config) : generator_(config) {}

ReadStatus SimSampleSource::read(ImuSample& sample,
                                 std::chrono::milliseconds /*timeout*/) noexcept {
  if (generator_.finished()) return ReadStatus::kEndOfStream;
  const std::uint64_t index = generator_.frames();
  const KvhFrame frame = generator_.next();
  const SimConfig& c = generator_.config();
  sample.t_ns = std::llround(static_cast<double>(index) * kNanosecondsPerSecond / c.rate_hz);
  const double gyro_scale = c.rotation == RotationFormat::kDelta ? c.rate_hz : 1.0;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    sample.gyro_rad_s[axis] = static_cast<double>(frame.gyro[axis]) * gyro_scale;
    sample.accel_m_s2[axis] = static_cast<double>(frame.accel_g[axis]) * kStandardGravity_m_s2;
  }
  sample.temperature_c = static_cast<double>(frame.temperature);
  sample.status = frame.status;
  sample.sequence = static_cast<std::uint8_t>(index % kSequenceModulus);
  ++health_.frames_ok;
  return ReadStatus::kSample;
}

std::string SimSampleSource::describe() const {
  return "sim samples (no byte path) " + describe_simulation(generator_.config());
}

std::string describe_simulation(const SimConfig& c) {
  char attitude[160];
  if (c.poses.empty()) {
    std::snprintf(attitude, sizeof attitude, "heading %g deg, pitch %g deg, roll %g deg",
                  c.heading_deg, c.pitch_deg, c.roll_deg);
  } else {
    std::snprintf(attitude, sizeof attitude, "%zu poses (first: %g s hold), %g s", c.poses.size(),
                  c.poses.front().hold_s, schedule_duration_s(c));
  }
  char text[512];
  std::snprintf(text, sizeof text,
                "%s, lat %g deg, height %g m, arw %g deg/sqrt(h), accel noise %g mg/sqrt(Hz), "
                "gyro bias (%g, %g, %g) deg/h, accel bias (%g, %g, %g) mg, seed %llu",
                attitude, c.lat_deg, c.height_m, c.arw_deg_sqrt_h, c.accel_noise_mg_sqrt_hz,
                c.gyro_bias_deg_h[0], c.gyro_bias_deg_h[1], c.gyro_bias_deg_h[2],
                c.accel_bias_mg[0], c.accel_bias_mg[1], c.accel_bias_mg[2],
                static_cast<unsigned long long>(c.seed));
  return text;
}

}  // namespace gyrocompass::hal::sim
