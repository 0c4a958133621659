#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>

#include "gyrocompass/config/config.hpp"
#include "gyrocompass/estimator/alignment/static_aligner.hpp"
#include "gyrocompass/hal/imu_source.hpp"

namespace gyrocompass::tools {

/// Result of north seeking over a whole recording (`gyrocompass align`).
struct OfflineAlignment {
  estimator::AlignmentSolution solution;  ///< the aligner's answer after the last sample
  hal::SourceHealth source_health;        ///< decoder counters at the end
  std::string source_description;
  double latitude_deg = 0.0;       ///< [deg]
  double height_m = 0.0;           ///< [m]
  double window_s = 0.0;           ///< averaging window asked for [s]
  std::uint64_t samples_read = 0;  ///< samples the source delivered
  bool stopped = false;            ///< interrupted before the end of the stream
};

/// Reads `source` to its end (read_all()) and feeds a StaticAligner configured from `config`
/// (latitude, height, alignment). No DDS. Stops early when `stop` becomes true.
/// @throws std::runtime_error when the source delivered no sample at all (the message names the
///         source and the decoder counters), or when it delivered nothing for `stall_timeout`
///         (a device that sends nothing); std::invalid_argument for bad earth/aligner settings.
[[nodiscard]] OfflineAlignment align_recording(
    hal::ImuSource& source, const config::Config& config, const std::atomic<bool>* stop = nullptr,
    std::chrono::milliseconds stall_timeout = std::chrono::seconds(10));

}  // namespace gyrocompass::tools
