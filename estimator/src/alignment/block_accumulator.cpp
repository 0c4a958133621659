#include "gyrocompass/estimator/alignment/block_accumulator.hpp"

#include <cmath>
#include <limits>

#include "gyrocompass/common/units.hpp"

namespace gyrocompass::estimator {

BlockAccumulator::BlockAccumulator(double block_s) noexcept
    : block_s_(block_s), block_len_ns_(std::llround(block_s * common::kNsPerS)) {}

std::int64_t BlockAccumulator::elapsed_ns(std::int64_t earlier, std::int64_t later) noexcept {
  const std::uint64_t d = static_cast<std::uint64_t>(later) - static_cast<std::uint64_t>(earlier);
  constexpr auto kMax = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
  return d > kMax ? std::numeric_limits<std::int64_t>::max() : static_cast<std::int64_t>(d);
}

BlockAccumulator::Step BlockAccumulator::next(std::int64_t t_ns) const noexcept {
  Step step;
  if (!have_last_) return step;
  if (t_ns < last_t_ns_) {
    step.backwards = true;
    step.close_first = true;
    return step;
  }
  step.interval_ns = elapsed_ns(last_t_ns_, t_ns);
  step.gap = step.interval_ns >= block_len_ns_;
  step.close_first = block_.count > 0 && elapsed_ns(block_.t_first_ns, t_ns) >= block_len_ns_;
  return step;
}

bool BlockAccumulator::add(std::int64_t t_ns, const Step& step) noexcept {
  if (block_.count == 0) block_.t_first_ns = t_ns;
  ++block_.count;
  block_.t_last_ns = t_ns;
  const std::int64_t interval = step.interval_ns;
  if (interval > 0) last_any_interval_ns_ = interval;
  // Equal stamps (bursts of host arrival times) count as intervals of 0, so that the mean period
  // of a burst pattern is right; gaps do not count.
  if (interval >= 0 && interval < block_len_ns_) {
    block_.interval_sum_ns += interval;
    ++block_.interval_count;
    last_interval_ns_ = interval;
  }
  last_t_ns_ = t_ns;
  have_last_ = true;
  // Full as soon as the block spans the block length (its last sample covers one more period),
  // so that the answer does not wait for the next sample. The block's own mean interval predicts
  // the period (robust to jitter and bursts); the last interval serves for its first sample.
  const std::int64_t period_ns =
      block_.interval_count > 0
          ? block_.interval_sum_ns / static_cast<std::int64_t>(block_.interval_count)
          : last_interval_ns_;
  return period_ns >= 0 && elapsed_ns(block_.t_first_ns, t_ns) >= block_len_ns_ - period_ns;
}

double BlockAccumulator::period_s(const Block& block) const noexcept {
  if (block.interval_count > 0 && block.interval_sum_ns > 0) {
    return static_cast<double>(block.interval_sum_ns) / static_cast<double>(block.interval_count) /
           common::kNsPerS;
  }
  // No usable interval in this block: samples further apart than the block length (every block
  // holds one sample), or a lone sample after a gap.
  if (last_interval_ns_ > 0) return static_cast<double>(last_interval_ns_) / common::kNsPerS;
  if (last_any_interval_ns_ > 0) {
    return static_cast<double>(last_any_interval_ns_) / common::kNsPerS;
  }
  return block_s_;
}

BlockAccumulator::Timing BlockAccumulator::take() noexcept {
  Timing timing;
  timing.count = block_.count;
  timing.t_first_ns = block_.t_first_ns;
  timing.t_last_ns = block_.t_last_ns;
  timing.period_s = period_s(block_);
  block_ = Block{};
  return timing;
}

}  // namespace gyrocompass::estimator
