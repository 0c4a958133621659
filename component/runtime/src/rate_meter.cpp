#include "gyrocompass/runtime/rate_meter.hpp"

namespace gyrocompass::runtime {

double RateMeter::update(std::uint64_t samples_total, std::int64_t host_ns) noexcept {
  double rate_hz = 0.0;
  if (started_ && host_ns > last_ns_) {
    rate_hz = static_cast<double>(samples_total - last_samples_) * 1e9 /
              static_cast<double>(host_ns - last_ns_);
  }
  started_ = true;
  last_samples_ = samples_total;
  last_ns_ = host_ns;
  return rate_hz;
}

}  // namespace gyrocompass::runtime
