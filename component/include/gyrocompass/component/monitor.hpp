#pragma once

// `gyrocompass monitor`: one terminal screen listing every gyrocompass on a DDS domain, from
// their Heading, Health and Navigation samples (docs/monitor.md). The screen is a pure function of
// the rows (render_monitor), so it is tested without DDS or a terminal.

#include <gyrocompass.h>

#include <cstdint>
#include <map>
#include <string>

#include "gyrocompass/runtime/stop_flag.hpp"

namespace gyrocompass::component {

/// What the monitor knows of one sensor_id, from its latest Heading, Health and Navigation.
struct MonitorRow {
  bool has_heading = false;
  bool has_health = false;
  std::int64_t heading_seen_ns = 0;  ///< steady clock when the last Heading arrived
  std::int64_t health_seen_ns = 0;   ///< steady clock when the last Health arrived
  // Heading
  std::string state = "-";  ///< Heading.state, else Health.state
  double heading_deg = 0.0;
  double heading_std_deg = 0.0;
  double progress = 0.0;
  // Health
  std::string source_state = "-";
  std::string device_state = "-";
  double measured_rate_hz = 0.0;
  double nominal_rate_hz = 0.0;
  std::uint64_t errors = 0;  ///< decoder, I/O, publish and input errors (the sum)
  std::string last_error;
  std::string campaign_state;
  std::string campaign_prompt;
  std::uint32_t heading_readers = 0;
  std::uint32_t attitude_readers = 0;
  std::uint32_t health_readers = 0;
  // Health: the aiding inputs (Velocity, Depth) and the method that uses them
  std::string alignment_method;
  std::uint64_t velocities_used = 0;      ///< by the filter
  std::uint64_t velocities_gated = 0;     ///< refused by the filter's innovation gate
  std::uint64_t velocities_rejected = 0;  ///< refused by the component (range, stamp, triad)
  std::uint64_t depths_used = 0;
  std::uint64_t depths_gated = 0;
  std::uint64_t depths_rejected = 0;
  // Navigation (alignment.method filter)
  bool has_navigation = false;
  std::int64_t navigation_seen_ns = 0;  ///< steady clock when the last Navigation arrived
  bool velocity_aided = false;
  bool depth_aided = false;
  double speed_m_s = 0.0;           ///< |velocity_ned_m_s|
  double horizontal_m = 0.0;        ///< hypot(north, east) of position_ned_m: from the start
  double horizontal_sigma_m = 0.0;  ///< sqrt(var N + var E) of position_covariance_m2 (DRMS)
};

using MonitorRows = std::map<std::string, MonitorRow>;  ///< by sensor_id

void update_row(MonitorRow& row, const gyrocompass_Heading& heading, std::int64_t now_ns);
void update_row(MonitorRow& row, const gyrocompass_Health& health, std::int64_t now_ns);
void update_row(MonitorRow& row, const gyrocompass_Navigation& navigation, std::int64_t now_ns);

/// The screen: a title line, a header and one line per sensor_id (sorted), then the last error of
/// each sensor that has one, then (when a sensor runs the filter or sent Navigation) a second
/// table of the navigation and aiding columns, one line per such sensor_id. No terminal control
/// characters (run_monitor adds them).
/// @param now_ns steady clock now, for the AGE column (seconds since the last sample)
[[nodiscard]] std::string render_monitor(const MonitorRows& rows, std::uint32_t domain_id,
                                         std::int64_t now_ns, bool tether);

struct MonitorOptions {
  std::uint32_t domain_id = 0;
  double refresh_s = 0.5;   ///< screen period
  double duration_s = 0.0;  ///< exit after this long, 0: until stopped
  bool ansi = true;         ///< clear the screen and home the cursor before each frame
  bool tether = false;      ///< shown in the title (the profile is selected by the caller)
};

/// Subscribes to Heading, Health and Navigation on `options.domain_id` and writes a frame to stdout
/// every refresh_s until `stop` or duration_s. Returns 0. @throws dds::Error when an entity fails.
int run_monitor(const MonitorOptions& options, runtime::StopFlag& stop);

}  // namespace gyrocompass::component
