#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gyrocompass/estimator/allan/allan_accumulator.hpp"
#include "gyrocompass/estimator/allan/noise_readout.hpp"
#include "gyrocompass/hal/imu_source.hpp"

namespace gyrocompass::tools {

/// Settings of `gyrocompass allan`.
struct AllanRunOptions {
  estimator::AllanConfig allan;
  std::uint64_t max_samples = 0;  ///< stop after this many samples (0 = the whole recording)
  const std::atomic<bool>* stop = nullptr;
};

/// Allan deviation of the six axes of a recording and the noise terms read off it.
/// Channels 0-2: gyro x, y, z [rad/s]; 3-5: accelerometer x, y, z [m/s^2].
struct AllanRun {
  std::string source_description;
  std::uint64_t samples = 0;
  double rate_hz = 0.0;  ///< measured from the device time stamps
  double duration_s = 0.0;
  bool stopped = false;
  std::size_t memory_bytes = 0;  ///< of the accumulator (independent of the record length)
  std::vector<estimator::AllanPoint> curve;  ///< taus from the measured sample period
  std::array<estimator::ChannelNoise, 6> noise{};
  /// The config's noise keys from the measurement: the largest axis (the sigma must not promise
  /// more than the worst axis delivers); 0 when not measurable.
  double gyro_arw_deg_sqrt_h = 0.0;
  double accel_noise_mg_sqrt_hz = 0.0;
};

/// Streams `source` through an AllanAccumulator (bounded memory, any record length).
/// @throws std::runtime_error for a source that delivers nothing or fewer than 100 samples.
[[nodiscard]] AllanRun run_allan(hal::ImuSource& source, const AllanRunOptions& options = {});

/// Report: per axis ARW / VRW, bias instability (or its upper bound), random walk; the curve as a
/// table (gyro in deg/h, accelerometer in mg); a config snippet with the noise keys.
[[nodiscard]] std::string allan_text(const AllanRun& run);

/// One JSON object: source, samples, rate_hz, duration_s, memory_bytes, curve [{tau_s,
/// gyro_adev_rad_s [3], accel_adev_m_s2 [3], clusters}], per-axis noise, and "config" with
/// noise.gyro_arw_deg_sqrt_h and noise.accel_noise_mg_sqrt_hz.
[[nodiscard]] nlohmann::json allan_json(const AllanRun& run);

/// Tab-separated curve for plotting: tau_s, gyro x/y/z [deg/h], accel x/y/z [mg], clusters.
[[nodiscard]] std::string allan_tsv(const AllanRun& run);

/// Result of plot_allan().
struct PlotOutcome {
  bool plotted = false;     ///< the PNG was written
  std::string data_path;    ///< the TSV written next to it
  std::string script_path;  ///< the gnuplot script written next to it
  std::string message;      ///< what happened (e.g. "gnuplot not found: ...")
};

/// Writes PNG_PATH.tsv and PNG_PATH.gp (a gnuplot script: log-log, gyro and accelerometer
/// panels, the white-noise lines read off) and runs `gnuplot` (looked up in PATH) on it. Without
/// gnuplot the data and script stay and the message says how to get the plot.
/// @throws std::runtime_error when the data or script cannot be written.
PlotOutcome plot_allan(const AllanRun& run, const std::string& png_path);

}  // namespace gyrocompass::tools
