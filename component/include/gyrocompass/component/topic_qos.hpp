#pragma once

#include "gyrocompass/component/dds/qos.hpp"

namespace gyrocompass::component {

// QoS of this slice (docs/topics.md). Writers never block (reliability max_blocking_time 0): a
// write that cannot be queued fails and is counted in Health instead of stalling the sample loop.

/// Heading, Attitude writers: RELIABLE (max_blocking_time 0), KEEP_LAST 1, VOLATILE.
/// "Latest value" reliability: a superseded sample is not resent.
[[nodiscard]] dds::Qos latest_value_writer_qos();
/// Heading, Attitude readers: RELIABLE, KEEP_LAST `depth`, VOLATILE (matches the writer; the
/// reader-side depth only decides how many unread samples it buffers).
[[nodiscard]] dds::Qos latest_value_reader_qos(int depth = 16);

/// Health (and Calibration) writers: RELIABLE (max_blocking_time 0), TRANSIENT_LOCAL,
/// KEEP_LAST 1: a late-joining reader gets the latest report.
[[nodiscard]] dds::Qos status_writer_qos();
/// Health, Calibration readers: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST `depth`.
[[nodiscard]] dds::Qos status_reader_qos(int depth = 16);

/// ImuSample (raw stream, not published in this slice): BEST_EFFORT, KEEP_LAST `depth`,
/// VOLATILE on both sides; a best-effort reader matches both a best-effort and a reliable writer.
[[nodiscard]] dds::Qos sensor_stream_qos(int depth = 64);

}  // namespace gyrocompass::component
