#pragma once

#include <cstdint>

namespace gyrocompass::estimator {

/// Cuts a stream of sample time stamps (device time, integer ns) into blocks of block_s: the one
/// block timing of the StaticAligner and the StaticDetector. It keeps the timing only (first and
/// last stamp, sample count, the sample intervals); the users keep their own sums.
///
/// Rules (documented with StaticAligner):
/// - A block starts with a sample and is full as soon as it spans block_s: its last sample plus
///   one mean sample period reaches block_s after its first sample.
/// - A sample arriving block_s or more after the block's first sample starts the next block;
///   an interval of block_s or more between two samples is a gap (it is not a sample interval).
/// - Time running backwards ends the block.
/// - Intervals are computed saturating, never overflowing on absurd stamps.
/// - A block's sample period is the mean of its intervals in [0, block_s); without one, the last
///   such interval seen, else the last positive interval of any length, else block_s.
/// noexcept and allocation-free.
class BlockAccumulator {
 public:
  /// What the next sample means for the open block, before it is added.
  struct Step {
    std::int64_t interval_ns = -1;  ///< to the previous sample; -1: first sample or backwards
    bool backwards = false;         ///< its stamp is before the previous one
    bool gap = false;               ///< interval_ns >= block length
    bool close_first = false;       ///< the open block ends before this sample
  };
  /// The timing of a closed block.
  struct Timing {
    std::uint64_t count = 0;  ///< samples
    std::int64_t t_first_ns = 0;
    std::int64_t t_last_ns = 0;
    double period_s = 0.0;  ///< mean sample period (see the rules above) [s]
  };

  /// @param block_s block length [s], > 0 (rounded to whole ns)
  explicit BlockAccumulator(double block_s = 1.0) noexcept;

  /// Classifies the sample at `t_ns` against the stream and the open block. Changes nothing:
  /// close the block (take()) when close_first, then add().
  [[nodiscard]] Step next(std::int64_t t_ns) const noexcept;
  /// Adds the sample at `t_ns` (with the step next() gave for it) to the open block; returns
  /// true when the block is now full (take() it).
  bool add(std::int64_t t_ns, const Step& step) noexcept;
  /// The open block's timing; the open block is emptied (the stream history is kept).
  Timing take() noexcept;
  /// Empties the open block without closing it (the stream history is kept).
  void drop_block() noexcept { block_ = Block{}; }

  [[nodiscard]] std::uint64_t count() const noexcept { return block_.count; }
  [[nodiscard]] std::int64_t block_len_ns() const noexcept { return block_len_ns_; }

  /// later - earlier for later >= earlier, saturated instead of overflowing.
  [[nodiscard]] static std::int64_t elapsed_ns(std::int64_t earlier, std::int64_t later) noexcept;

 private:
  struct Block {
    std::uint64_t count = 0;
    std::int64_t t_first_ns = 0;
    std::int64_t t_last_ns = 0;
    std::int64_t interval_sum_ns = 0;  // intervals in [0, block length) ending at its samples
    std::uint64_t interval_count = 0;
  };
  [[nodiscard]] double period_s(const Block& block) const noexcept;

  double block_s_;
  std::int64_t block_len_ns_;
  Block block_;
  bool have_last_ = false;
  std::int64_t last_t_ns_ = 0;             // last sample
  std::int64_t last_interval_ns_ = -1;     // last interval in [0, block length) (-1: none yet)
  std::int64_t last_any_interval_ns_ = 0;  // last positive interval of any length
};

}  // namespace gyrocompass::estimator
