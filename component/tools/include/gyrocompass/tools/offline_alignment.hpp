#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include "gyrocompass/config/config.hpp"
#include "gyrocompass/estimator/alignment/aligner.hpp"
#include "gyrocompass/hal/imu_source.hpp"
#include "gyrocompass/tools/aiding_replay.hpp"

namespace gyrocompass::tools {

/// The aligner's view at one moment of a recording (`align --every`).
struct AlignmentSnapshot {
  double t_s = 0.0;  ///< device time since the first sample [s]
  estimator::AlignmentSolution solution;
  bool has_filter = false;         ///< the method is filter: `filter` is meaningful
  estimator::FilterStatus filter;  ///< the filter's biases, sigmas and motion
};

/// Why align_recording() returned.
enum class AlignEnd : std::uint8_t {
  kEndOfStream,  ///< the source ended (a file)
  kAligned,      ///< until_aligned and the state reached ALIGNED
  kDuration,     ///< duration_s of device time passed
  kStopped,      ///< `stop` became true
};
[[nodiscard]] const char* to_string(AlignEnd end) noexcept;

/// Options of align_recording(); the defaults read the whole source and report only the end.
struct AlignOptions {
  /// Calls on_every every every_s of device time (0 = never) [s], > 0.
  double every_s = 0.0;
  std::function<void(const AlignmentSnapshot&)> on_every;
  /// Return as soon as the state is ALIGNED (a live source, which has no end).
  bool until_aligned = false;
  /// Return after this much device time since the first sample (0 = no limit) [s].
  double duration_s = 0.0;
  /// Called once per second of device time (progress while a live source is read).
  std::function<void(const AlignmentSnapshot&)> on_progress;
  /// DVL / depth logs merged by time into the replay (filter only; nullptr = none). Its rows
  /// are handed after the IMU sample whose device time reaches them.
  AidingReplay* aiding = nullptr;
  /// Changes the filter settings after config::filter_config() (align's DVL mount options).
  std::function<void(estimator::FilterConfig&)> adjust_filter;
  /// Calls on_navigation every navigation_every_s of device time (0 = never) and once after
  /// the last sample, with the device time of the sample [ns], the state and the filter's
  /// navigation solution (filter only).
  double navigation_every_s = 0.0;
  std::function<void(std::int64_t, estimator::AlignmentState, const estimator::NavigationSolution&)>
      on_navigation;
};

/// Result of north seeking over a recording or a live source (`gyrocompass align`).
struct OfflineAlignment {
  estimator::AlignmentSolution solution;  ///< the aligner's answer after the last sample
  estimator::AlignmentMethod method = estimator::AlignmentMethod::kTriad;
  bool has_filter = false;  ///< method filter: `filter` holds its status
  estimator::FilterStatus filter;
  hal::SourceHealth source_health;  ///< decoder counters at the end
  std::string source_description;
  double latitude_deg = 0.0;       ///< [deg]
  double height_m = 0.0;           ///< [m]
  double window_s = 0.0;           ///< averaging window asked for [s]
  std::uint64_t samples_read = 0;  ///< samples the source delivered
  double duration_s = 0.0;         ///< device time from the first to the last sample [s]
  bool stopped = false;            ///< interrupted before the end of the stream
  AlignEnd end = AlignEnd::kEndOfStream;
  bool has_navigation = false;  ///< method filter: `navigation` holds its last solution
  estimator::NavigationSolution navigation;
  bool has_velocity_file = false;  ///< --velocity was replayed: velocity_file is meaningful
  bool has_depth_file = false;
  AidingFileCounters velocity_file;
  AidingFileCounters depth_file;
};

/// Reads `source` to its end (read_all()) and feeds the aligner that config.alignment_method
/// selects (config::make_aligner: latitude, height, alignment, filter keys). No DDS. Stops early
/// when `stop` becomes true, or as `options` say.
/// @throws std::invalid_argument for options.aiding with the triad method;
///         AidingCsvError for a bad aiding row.
/// @throws std::runtime_error when the source delivered no sample at all (the message names the
///         source and the decoder counters), or when it delivered nothing for `stall_timeout`
///         (a device that sends nothing); std::invalid_argument for bad earth/aligner settings.
[[nodiscard]] OfflineAlignment align_recording(
    hal::ImuSource& source, const config::Config& config, const std::atomic<bool>* stop = nullptr,
    std::chrono::milliseconds stall_timeout = std::chrono::seconds(10),
    const AlignOptions& options = {});

}  // namespace gyrocompass::tools
