#include "gyrocompass/hal/sim/sim_channel.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "gyrocompass/hal/sim/sim_sample_source.hpp"

namespace gyrocompass::hal::sim {

SimChannel::SimChannel(const SimConfig& config) : generator_(config) {}

ChannelRead SimChannel::read_some(std::span<std::uint8_t> buffer,
                                  std::chrono::milliseconds /*timeout*/) noexcept {
  std::size_t written = 0;
  const auto copy_partial = [&] {
    const std::size_t count = std::min(kFormatASize - partial_offset_, buffer.size() - written);
    std::memcpy(buffer.data() + written, partial_.data() + partial_offset_, count);
    partial_offset_ += count;
    written += count;
  };
  if (partial_offset_ < kFormatASize) copy_partial();
  while (buffer.size() - written >= kFormatASize && !generator_.finished()) {
    const auto bytes = encode_format_a(generator_.next());
    std::memcpy(buffer.data() + written, bytes.data(), kFormatASize);
    written += kFormatASize;
  }
  if (written < buffer.size() && !generator_.finished()) {
    partial_ = encode_format_a(generator_.next());
    partial_offset_ = 0;
    copy_partial();
  }
  if (written > 0) return {ChannelStatus::kData, written};
  return {buffer.empty() ? ChannelStatus::kTimeout : ChannelStatus::kEnd, 0};
}

std::string SimChannel::describe() const {
  const SimConfig& c = generator_.config();
  if (!c.poses.empty()) return "sim " + describe_simulation(c);
  char text[512];
  std::snprintf(text, sizeof text,
                "sim heading %g deg, pitch %g deg, roll %g deg, lat %g deg, height %g m, "
                "arw %g deg/sqrt(h), accel noise %g mg/sqrt(Hz), gyro bias (%g, %g, %g) deg/h, "
                "accel bias (%g, %g, %g) mg, seed %llu, duration %g s",
                c.heading_deg, c.pitch_deg, c.roll_deg, c.lat_deg, c.height_m, c.arw_deg_sqrt_h,
                c.accel_noise_mg_sqrt_hz, c.gyro_bias_deg_h[0], c.gyro_bias_deg_h[1],
                c.gyro_bias_deg_h[2], c.accel_bias_mg[0], c.accel_bias_mg[1], c.accel_bias_mg[2],
                static_cast<unsigned long long>(c.seed), c.duration_s);
  return text;
}

}  // namespace gyrocompass::hal::sim
