#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>

#include "gyrocompass/hal/byte_channel.hpp"
#include "gyrocompass/hal/imu_source.hpp"

namespace gyrocompass::hal {

/// No limit for the writers below.
inline constexpr std::uint64_t kNoLimit = std::numeric_limits<std::uint64_t>::max();

/// Copies the raw bytes of `channel` to `path` until the channel ends (or `max_bytes` are
/// written); timeouts are waited out. The file is written as `<path>.tmp` and renamed on
/// success, so a failure never leaves a partial recording. Returns the bytes written.
/// Throws SourceError naming the path on I/O errors, or the channel on a channel error.
std::uint64_t write_kvh_recording(ByteChannel& channel, const std::filesystem::path& path,
                                  std::uint64_t max_bytes = kNoLimit);

/// Writes every sample of `source` (until kEndOfStream or `max_samples`) as CSV with the header
/// line `t_s,gx,gy,gz,ax,ay,az` and %.9e numbers [s, rad/s, m/s^2]; CsvFileSource reads it
/// back. Same tmp-and-rename and error behaviour as write_kvh_recording(). Returns the samples
/// written.
std::uint64_t write_csv_recording(ImuSource& source, const std::filesystem::path& path,
                                  std::uint64_t max_samples = kNoLimit);

}  // namespace gyrocompass::hal
