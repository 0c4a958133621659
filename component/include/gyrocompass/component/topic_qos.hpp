#pragma once

#include <chrono>
#include <cstdint>

#include "gyrocompass/component/dds/qos.hpp"
#include "gyrocompass/config/choices.hpp"

namespace gyrocompass::component {

// QoS per topic kind; docs/qos.md gives the reasons and what readers must request to match.
// Writers never block (reliability max_blocking_time 0): a write that cannot be queued fails and
// is counted in Health instead of stalling the sample loop.

/// OWNERSHIP of Heading and Attitude: the config's dds.ownership, used as it is (kShared,
/// kExclusive). Readers must use the same kind.
using Ownership = config::Ownership;

/// What the Heading/Attitude QoS is derived from.
struct NavigationQosSettings {
  double publish_rate_hz = 10.0;  ///< publish.heading_rate_hz [Hz], > 0
  double attitude_rate_hz = 0.0;  ///< publish.attitude_rate_hz [Hz]; 0 = with every Heading
  Ownership ownership = Ownership::kShared;
  std::int32_t ownership_strength = 0;  ///< EXCLUSIVE only: the higher wins, >= 0
};

/// Time policies of Heading/Attitude for one publish rate.
struct NavigationTiming {
  std::chrono::nanoseconds deadline;  ///< offered deadline: 3 publish periods
  std::chrono::nanoseconds lifespan;  ///< 5 publish periods (0.5 s at 10 Hz)
  std::chrono::nanoseconds lease;     ///< automatic liveliness lease: 10 periods, at least 1 s
};
[[nodiscard]] NavigationTiming navigation_timing(double publish_rate_hz);

/// The two navigation topics; Attitude may be published slower than Heading.
enum class NavigationTopic : std::uint8_t { kHeading, kAttitude };
/// Timing of one navigation topic: deadline and lifespan follow that topic's own rate (Attitude
/// at 1 Hz offers 3 s, not Heading's 300 ms); the lease follows Heading's rate for both, as
/// automatic liveliness is the process's, not the topic's.
[[nodiscard]] NavigationTiming navigation_timing(const NavigationQosSettings& settings,
                                                 NavigationTopic topic);

/// Heading, Attitude writers: RELIABLE (max_blocking_time 0), KEEP_LAST 3, VOLATILE, DEADLINE,
/// LIFESPAN, LIVELINESS AUTOMATIC (navigation_timing() of `topic`), OWNERSHIP per `settings`.
/// "Latest value" reliability: a superseded sample is not resent.
[[nodiscard]] dds::Qos latest_value_writer_qos(const NavigationQosSettings& settings = {},
                                               NavigationTopic topic = NavigationTopic::kHeading);
/// Heading, Attitude readers: RELIABLE, KEEP_LAST `depth`, VOLATILE, no deadline or liveliness
/// request (they match any rate), OWNERSHIP `ownership` (must equal the writers'). The reader-side
/// depth only decides how many unread samples it buffers.
[[nodiscard]] dds::Qos latest_value_reader_qos(int depth = 16,
                                               Ownership ownership = Ownership::kShared);

/// Health (and Calibration) writers: RELIABLE (max_blocking_time 0), TRANSIENT_LOCAL,
/// KEEP_LAST 1: a late-joining reader gets the latest report.
[[nodiscard]] dds::Qos status_writer_qos();
/// Health, Calibration readers: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST `depth`.
[[nodiscard]] dds::Qos status_reader_qos(int depth = 16);

/// Partition of the raw ImuSample stream: readers outside it (a topside tool with default QoS)
/// do not match, so the stream does not cross the tether unless asked for by name.
inline constexpr const char* kOnboardPartition = "onboard";

/// ImuSample (raw stream, off unless publish.imu_rate_hz > 0): BEST_EFFORT, KEEP_LAST `depth`,
/// VOLATILE, partition kOnboardPartition on both sides; a best-effort reader matches both a
/// best-effort and a reliable writer.
[[nodiscard]] dds::Qos sensor_stream_qos(int depth = 64);

}  // namespace gyrocompass::component
