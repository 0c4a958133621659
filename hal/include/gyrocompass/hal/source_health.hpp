#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>

#include "gyrocompass/hal/device_state.hpp"
#include "gyrocompass/hal/kvh_bit.hpp"

namespace gyrocompass::hal {

/// Counters every IMU source keeps. Monotonic over the life of the source (the counters; the
/// state, rate, temperature and BIT fields are the latest values).
struct SourceHealth {
  std::uint64_t frames_ok = 0;        ///< frames/lines decoded and delivered
  std::uint64_t crc_errors = 0;       ///< frames with a valid header whose CRC did not match
  std::uint64_t resyncs = 0;          ///< times the decoder had to hunt for a header
  std::uint64_t bytes_discarded = 0;  ///< bytes skipped while hunting (garbage, broken frames)
  std::uint64_t sequence_gaps = 0;    ///< frames missing according to the 7-bit sequence counter
  std::uint64_t truncated_bytes = 0;  ///< bytes of an incomplete frame at the end of the stream
                                      ///< or when the link was lost
  std::uint64_t parse_errors = 0;     ///< text lines that could not be parsed (CSV)
  std::uint64_t io_errors = 0;        ///< transport faults reported (ReadStatus::kError): a lost
                                      ///< link, each failed reopen, a file read failure
  /// Frames whose status byte flagged an axis invalid: gyro X,Y,Z then accel X,Y,Z.
  std::array<std::uint64_t, 6> axis_invalid{};
  std::string last_error;  ///< most recent error text, empty if none

  // --- device time line (every KVH stream) ---
  std::uint64_t sequence_gap_events = 0;  ///< discontinuities; sequence_gaps counts their frames
  double rate_used_hz = 0.0;  ///< rate behind t_ns and delta -> rate [Hz]: measured if known,
                              ///< else the declared rate; 0 for sources without one (CSV)
  /// Output rate measured from host arrival times [Hz]; 0 = not measured (not a live device,
  /// too little data yet, or the fit was implausible: see rate_implausible).
  double measured_rate_hz = 0.0;
  bool rate_implausible = false;      ///< a fit exists but is off the declared rate by > the limit
  double arrival_jitter_s = 0.0;      ///< RMS of arrival times about the fitted device clock [s]
  std::uint64_t timing_outliers = 0;  ///< arrivals too far off the fit to be used in it

  // --- temperature ---
  double temperature_c = std::numeric_limits<double>::quiet_NaN();  ///< last frame [degC]
  double over_temperature_limit_c = 75.0;     ///< limit of the checks below [degC]
  std::uint64_t over_temperature_frames = 0;  ///< frames above the limit
  bool over_temperature = false;              ///< the last frame was above the limit

  // --- live link (serial, CAN); defaults for files and the simulator ---
  DeviceState device_state = DeviceState::kNotApplicable;  ///< latest link state
  std::uint64_t disconnects = 0;           ///< links lost (I/O error, hang-up, stall reopen)
  std::uint64_t reconnects = 0;            ///< successful reopenings after a loss
  std::uint64_t reconnect_failures = 0;    ///< reopen attempts that failed
  std::uint64_t stalls = 0;                ///< episodes without bytes for the stall limit
  std::uint64_t can_error_frames = 0;      ///< CAN error frames (CAN_ERR_FLAG) received
  std::uint64_t can_dropped_messages = 0;  ///< CAN messages abandoned incomplete (lost or
                                           ///< out-of-order frames of a sequence/set)
  std::uint64_t can_ignored_frames = 0;    ///< CAN frames not part of the mapping (ID, length,
                                           ///< classic/FD kind, RTR, malformed records)
  std::string can_last_error;              ///< class of the last CAN error frame, e.g. "bus-off"
  KvhBitReport bit;                        ///< last ?BIT result (queried = false if none)
};

}  // namespace gyrocompass::hal
