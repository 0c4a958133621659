#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace gyrocompass::estimator {

/// Options of AllanAccumulator; validated by its constructor.
struct AllanConfig {
  /// Smallest lag of the decimated levels, K: level L >= 1 computes lags [K, 2K) on averages of
  /// 2^L samples, so its clusters overlap with a stride of at most tau / K. [4, 1024]
  std::size_t base_lag = 32;
  /// Cluster times per octave (log-spaced). [1, 16]; at most base_lag.
  std::size_t points_per_octave = 4;
  /// A cluster time is reported once the series holds this many non-overlapping clusters
  /// (N / m). [2, 1e6]
  double min_clusters = 3.0;
};

/// One point of an Allan deviation curve.
struct AllanPoint {
  double tau_s = 0.0;        ///< cluster time [s]
  std::vector<double> adev;  ///< Allan deviation per channel, in the channel's units
  double clusters = 0.0;     ///< non-overlapping clusters in the data, N / m
  std::uint64_t terms = 0;   ///< overlapping second differences averaged
  /// Approximate 1-sigma relative uncertainty of adev, 1 / sqrt(2 (clusters - 1)).
  double relative_error = 0.0;
};

/// Streaming overlapping Allan deviation of several channels (gyro and accelerometer axes) at
/// log-spaced cluster times tau = m * 2^L * T0, in memory independent of the record length.
///
/// Level 0 takes the samples; level L + 1 takes the means of consecutive pairs of level L
/// (cascaded decimation). Each level keeps a ring of the cumulative sums theta of its series
/// and accumulates, for each of its lags m, the squared second differences
///   d_k = theta_{k+2m} - 2 theta_{k+m} + theta_k,   AVAR(m 2^L T0) = sum d_k^2 / (2 m^2 n),
/// over every k (fully overlapping on the level's grid). Level 0 covers lags [1, 2K), level
/// L >= 1 lags [K, 2K) (so tau from T0 up to the record length, each octave once). Samples are
/// offset by the first one before summing (cumulative sums stay small). Memory is fixed at
/// construction: kMaxLevels levels (records up to 2^kMaxLevels samples) of about
/// channels * (4K + 2 * lags) doubles each, 1.2 MiB for 6 channels and K = 32, whatever the
/// record length; add() never allocates.
class AllanAccumulator {
 public:
  /// Decimation levels kept: records up to 2^40 samples (35 years at 1 kHz).
  static constexpr std::size_t kMaxLevels = 40;

  /// @param sample_period_s T0 [s], > 0 (from the measured rate, not the nominal one)
  /// @param channels        number of channels per sample, [1, 64]
  /// @throws std::invalid_argument for out-of-range arguments.
  AllanAccumulator(double sample_period_s, std::size_t channels, const AllanConfig& config = {});

  /// Adds one sample: `values.size()` must equal channels() (asserted).
  void add(std::span<const double> values) noexcept;

  /// The curve so far: points with at least min_clusters clusters, increasing tau.
  [[nodiscard]] std::vector<AllanPoint> curve() const;

  [[nodiscard]] std::uint64_t samples() const noexcept { return samples_; }
  [[nodiscard]] std::size_t channels() const noexcept { return channels_; }
  [[nodiscard]] double sample_period_s() const noexcept { return period_s_; }
  /// Bytes held by the accumulator (its state, not the curve()).
  [[nodiscard]] std::size_t memory_bytes() const noexcept;

 private:
  struct Level {
    std::vector<std::size_t> lags;     // m of this level
    std::vector<double> theta;         // ring: cumulative sums, ring_size x channels
    std::vector<double> theta_last;    // theta at the newest index, per channel
    std::vector<double> sum_sq;        // lags x channels
    std::vector<std::uint64_t> count;  // lags
    std::vector<double> pending;       // a value waiting for its pair, per channel
    bool has_pending = false;
    std::uint64_t n = 0;  // values received
  };
  void push(std::size_t level, const double* values) noexcept;

  double period_s_;
  std::size_t channels_;
  AllanConfig config_;
  std::size_t ring_size_;
  std::vector<Level> levels_;
  std::vector<double> offset_;
  std::vector<double> scratch_;
  std::uint64_t samples_ = 0;
};

}  // namespace gyrocompass::estimator
