#include "gyrocompass/component/aiding_validation.hpp"

#include <spdlog/fmt/fmt.h>

#include <cmath>
#include <string_view>

#include "gyrocompass/component/idl_time.hpp"

namespace gyrocompass::component {

namespace {

constexpr std::uint32_t kMaxNanosec = 999'999'999;

// "" when x is finite and in (0, hi], else why not.
std::string check_sigma(const std::string& field, double x, double hi, const char* unit) {
  if (std::isfinite(x) && x > 0.0 && x <= hi) return {};
  return fmt::format("{} = {}: {}, allowed (0, {}] {}", field, x,
                     std::isfinite(x) ? "out of range" : "not a finite number", hi, unit);
}

}  // namespace

std::string check_stamp(const gyrocompass_Time& stamp) {
  if (stamp.nanosec > kMaxNanosec) {
    return fmt::format("stamp.nanosec = {}: out of range, allowed [0, {}] ns", stamp.nanosec,
                       kMaxNanosec);
  }
  if (stamp.sec == 0 && stamp.nanosec == 0) {
    return "stamp = 0: not set, the time of the measurement is needed (UTC, the IMU's clock)";
  }
  return {};
}

Validated<VelocityPing> validate_velocity(const gyrocompass_Velocity& msg) {
  Validated<VelocityPing> out;
  if (std::string why = check_stamp(msg.stamp); !why.empty()) {
    out.reason = std::move(why);
    return out;
  }
  VelocityPing& ping = out.value;
  ping.stamp_ns = from_idl_time(msg.stamp);
  ping.source = input_label(msg.source);
  ping.valid = msg.valid;
  if (msg.valid) {
    Eigen::Vector3d v;
    Eigen::Vector3d sigma;
    for (int i = 0; i < 3; ++i) {
      const auto k = static_cast<std::size_t>(i);
      std::string why =
          check_range(fmt::format("velocity_dvl_m_s[{}]", i).c_str(), msg.velocity_dvl_m_s[k],
                      -kMaxDvlSpeedM_s, kMaxDvlSpeedM_s, "m/s");
      if (why.empty()) {
        why =
            check_sigma(fmt::format("sigma_m_s[{}]", i), msg.sigma_m_s[k], kMaxDvlSigmaM_s, "m/s");
      }
      if (!why.empty()) {
        out.reason = std::move(why);
        return out;
      }
      v[i] = msg.velocity_dvl_m_s[k];
      sigma[i] = msg.sigma_m_s[k];
    }
    if (v.norm() > kMaxDvlSpeedM_s) {
      out.reason = fmt::format("|velocity_dvl_m_s| = {}: out of range, allowed [0, {}] m/s",
                               v.norm(), kMaxDvlSpeedM_s);
      return out;
    }
    ping.velocity_dvl_m_s = v;
    ping.sigma_m_s = sigma;
  }
  out.ok = true;
  return out;
}

Validated<DepthReading> validate_depth(const gyrocompass_Depth& msg) {
  Validated<DepthReading> out;
  if (std::string why = check_stamp(msg.stamp); !why.empty()) {
    out.reason = std::move(why);
    return out;
  }
  DepthReading& reading = out.value;
  reading.stamp_ns = from_idl_time(msg.stamp);
  reading.source = input_label(msg.source);
  reading.valid = msg.valid;
  if (msg.valid) {
    std::string why = check_range("depth_m", msg.depth_m, kMinDepthM, kMaxDepthM, "m");
    if (why.empty()) why = check_sigma("sigma_m", msg.sigma_m, kMaxDepthSigmaM, "m");
    if (!why.empty()) {
      out.reason = std::move(why);
      return out;
    }
    reading.depth_m = msg.depth_m;
    reading.sigma_m = msg.sigma_m;
  }
  out.ok = true;
  return out;
}

}  // namespace gyrocompass::component
