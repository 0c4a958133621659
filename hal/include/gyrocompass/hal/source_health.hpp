#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace gyrocompass::hal {

/// Counters every IMU source keeps. Monotonic over the life of the source.
struct SourceHealth {
  std::uint64_t frames_ok = 0;        ///< frames/lines decoded and delivered
  std::uint64_t crc_errors = 0;       ///< frames with a valid header whose CRC did not match
  std::uint64_t resyncs = 0;          ///< times the decoder had to hunt for a header
  std::uint64_t bytes_discarded = 0;  ///< bytes skipped while hunting (garbage, broken frames)
  std::uint64_t sequence_gaps = 0;    ///< frames missing according to the 7-bit sequence counter
  std::uint64_t truncated_bytes = 0;  ///< bytes of an incomplete frame at the end of the stream
  std::uint64_t parse_errors = 0;     ///< text lines that could not be parsed (CSV)
  std::uint64_t io_errors = 0;        ///< transport read failures (ReadStatus::kError)
  /// Frames whose status byte flagged an axis invalid: gyro X,Y,Z then accel X,Y,Z.
  std::array<std::uint64_t, 6> axis_invalid{};
  std::string last_error;  ///< most recent error text, empty if none
};

}  // namespace gyrocompass::hal
