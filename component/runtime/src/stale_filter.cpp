#include "gyrocompass/runtime/stale_filter.hpp"

#include <algorithm>

namespace gyrocompass::runtime {

bool StaleFilter::accept(std::int64_t source_stamp_ns, std::int64_t now_wall_ns) noexcept {
  if (!enabled()) {
    ++accepted_;
    return true;
  }
  const std::int64_t age_ns = now_wall_ns - source_stamp_ns;
  if (age_ns > max_age_ns_) {
    ++dropped_;
    oldest_dropped_ns_ = std::max(oldest_dropped_ns_, age_ns);
    return false;
  }
  if (age_ns < -max_age_ns_) ++from_future_;
  ++accepted_;
  return true;
}

}  // namespace gyrocompass::runtime
