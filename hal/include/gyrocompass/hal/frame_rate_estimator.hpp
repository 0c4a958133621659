#pragma once

#include <cstdint>

namespace gyrocompass::hal {

/// Settings of FrameRateEstimator.
struct FrameRateEstimatorConfig {
  double nominal_rate_hz = 1000.0;  ///< declared device rate [Hz], (0, 10000]
  double window_s = 20.0;           ///< forgetting time constant of the fit [s], [1, 3600]
  double min_span_s = 2.0;          ///< data span the fit needs before it counts [s], [0.1, 600]
  double max_deviation = 0.1;       ///< |measured / nominal - 1| above this is implausible, (0, 1)
  double outlier_s = 0.05;          ///< arrivals further off the fit are not used [s], > 0
};

/// Measures a device's true output rate from host arrival times: a weighted least-squares line
/// arrival_s = a + frame_index * period_s with exponential forgetting (time constant window_s),
/// so symmetric host jitter and USB-buffered bursts (arrivals late by up to the latency timer)
/// average out instead of moving the answer. Discontinuities (a reconnect) start a new segment:
/// segments share the slope but have their own intercept, so the rate survives a reconnect and
/// the unknown frame count across it never enters the fit.
/// Robustness: once the fit is valid, arrivals more than outlier_s off the line are counted and
/// skipped (a stalled host, a burst after a pause); a long run of them starts a new segment.
/// O(1) memory and time per frame; nothing throws; not thread-safe.
class FrameRateEstimator {
 public:
  /// `config` values outside their ranges are clamped into them.
  explicit FrameRateEstimator(const FrameRateEstimatorConfig& config = {}) noexcept;

  /// Adds a frame: `frame_index` = device frames since the stream start (gaps included),
  /// `arrival_ns` = host steady-clock time it arrived [ns]. An index that does not increase
  /// starts a new segment.
  void add(std::int64_t frame_index, std::int64_t arrival_ns) noexcept;
  /// The index/arrival relation restarts (reconnect, decoder reset); the slope is kept.
  void new_segment() noexcept;

  /// True when the fit spans min_span_s and its rate is plausible.
  [[nodiscard]] bool valid() const noexcept;
  /// The fitted rate [Hz] when valid(), else 0.
  [[nodiscard]] double measured_rate_hz() const noexcept;
  /// True when the fit spans min_span_s but its rate is off nominal by more than max_deviation.
  [[nodiscard]] bool implausible() const noexcept;
  /// The frame period to use [s]: measured when valid(), else nominal.
  [[nodiscard]] double period_s() const noexcept;
  /// RMS of the arrivals about the fitted line [s]; 0 before the fit has two points.
  [[nodiscard]] double residual_rms_s() const noexcept;
  /// Arrivals rejected as outliers.
  [[nodiscard]] std::uint64_t outliers() const noexcept { return outliers_; }
  /// Frames fitted (not outliers) since construction.
  [[nodiscard]] std::uint64_t frames_fitted() const noexcept { return fitted_; }
  /// The configuration after clamping.
  [[nodiscard]] const FrameRateEstimatorConfig& config() const noexcept { return config_; }

 private:
  struct Moments {  // weighted sums about the segment means (West's algorithm)
    double weight = 0.0;
    double sxx = 0.0;
    double sxy = 0.0;
    double syy = 0.0;
  };
  [[nodiscard]] bool has_span() const noexcept;
  [[nodiscard]] double slope_s() const noexcept;  // fitted period, 0 if unknown
  void decay(double frames) noexcept;
  void start_segment(std::int64_t frame_index, std::int64_t arrival_ns) noexcept;

  FrameRateEstimatorConfig config_;
  double tau_frames_ = 1.0;  // forgetting time constant in frames
  double min_sxx_ = 0.0;     // sxx of min_span_s of uniform frames
  Moments closed_;           // segments that ended (decayed)
  Moments current_;
  bool in_segment_ = false;
  std::int64_t x0_ = 0;     // segment origin: frame index
  std::int64_t y0_ns_ = 0;  // segment origin: arrival
  double mean_x_ = 0.0;     // current segment means (frames, s from the origin)
  double mean_y_ = 0.0;
  double last_x_ = 0.0;
  std::uint64_t outliers_ = 0;
  std::uint64_t outlier_run_ = 0;
  std::uint64_t fitted_ = 0;
};

}  // namespace gyrocompass::hal
