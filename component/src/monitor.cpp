#include "gyrocompass/component/monitor.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <vector>

#include "gyrocompass/common/text.hpp"
#include "gyrocompass/common/units.hpp"
#include "gyrocompass/component/alignment_state.hpp"
#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/reader.hpp"
#include "gyrocompass/component/dds/topic.hpp"
#include "gyrocompass/component/input_health.hpp"
#include "gyrocompass/component/topic_qos.hpp"
#include "gyrocompass/component/topic_types.hpp"

namespace gyrocompass::component {
namespace {

using common::format;

std::string without_prefix(const char* name, std::string_view prefix) {
  std::string_view text(name != nullptr ? name : "?");
  if (text.substr(0, prefix.size()) == prefix) text.remove_prefix(prefix.size());
  return std::string(text);
}

const char* text(const char* s) { return s != nullptr ? s : ""; }

std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// One column: header and width; the last column is not padded.
struct Column {
  const char* header;
  std::size_t width;
};
constexpr std::array kColumns = {
    Column{"SENSOR_ID", 16}, Column{"STATE", 15},  Column{"HEADING", 17}, Column{"PROGRESS", 24},
    Column{"SOURCE", 8},     Column{"DEVICE", 14}, Column{"RATE_HZ", 11}, Column{"ERRORS", 6},
    Column{"READERS", 7},    Column{"AGE_S", 5}};
// The navigation table (alignment.method filter): Navigation and the aiding counters of Health.
constexpr std::array kNavigationColumns = {
    Column{"NAVIGATION", 16},           Column{"DVL_AIDED", 9},
    Column{"DEPTH_AIDED", 11},          Column{"SPEED_M_S", 9},
    Column{"HORIZONTAL_M", 19},         Column{"DVL_USED/GATED/REJ", 18},
    Column{"DEPTH_USED/GATED/REJ", 20}, Column{"AGE_S", 5}};

template <std::size_t N>
std::string line_of(const std::array<Column, N>& columns, const std::array<std::string, N>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i > 0) line += ' ';
    line += cells[i];
    if (i + 1 < cells.size() && cells[i].size() < columns[i].width) {
      line.append(columns[i].width - cells[i].size(), ' ');
    }
  }
  return line;
}

template <std::size_t N>
std::string header_of(const std::array<Column, N>& columns) {
  std::array<std::string, N> header;
  for (std::size_t i = 0; i < N; ++i) header[i] = columns[i].header;
  return line_of(columns, header);
}

std::string counts(std::uint64_t used, std::uint64_t gated, std::uint64_t rejected) {
  return format("%llu/%llu/%llu", static_cast<unsigned long long>(used),
                static_cast<unsigned long long>(gated), static_cast<unsigned long long>(rejected));
}

const char* yes_no(bool b) { return b ? "yes" : "no"; }

// The navigation table, or "" when no sensor runs the filter or sent Navigation.
std::string navigation_table(const MonitorRows& rows, std::int64_t now_ns) {
  std::string lines;
  for (const auto& [id, row] : rows) {
    if (!row.has_navigation && row.alignment_method != "filter") continue;
    const bool nav = row.has_navigation;
    const std::array<std::string, kNavigationColumns.size()> cells = {
        id,
        nav ? yes_no(row.velocity_aided) : "-",
        nav ? yes_no(row.depth_aided) : "-",
        nav ? format("%.2f", row.speed_m_s) : "-",
        nav ? format("%.2f +/- %.2f", row.horizontal_m, row.horizontal_sigma_m) : "-",
        row.has_health ? counts(row.velocities_used, row.velocities_gated, row.velocities_rejected)
                       : "-",
        row.has_health ? counts(row.depths_used, row.depths_gated, row.depths_rejected) : "-",
        nav ? format("%.1f", static_cast<double>(now_ns - row.navigation_seen_ns) / 1e9) : "-"};
    lines += line_of(kNavigationColumns, cells) + '\n';
  }
  if (lines.empty()) return {};
  return header_of(kNavigationColumns) + '\n' + lines +
         "HORIZONTAL_M = horizontal distance from where the filter started +/- sqrt(var N + var "
         "E); USED by the filter, GATED = refused by its innovation gate, REJ = refused by the "
         "component (range, stamp)\n";
}

std::string progress_text(const MonitorRow& row) {
  if (row.campaign_state == "CAMPAIGN_COLLECTING" && !row.campaign_prompt.empty()) {
    return row.campaign_prompt;
  }
  if (!row.has_heading) return "-";
  if (row.state == "ALIGNED" || row.state == "NAVIGATING") return "100%";
  return format("%.0f%%", std::clamp(row.progress, 0.0, 1.0) * 100.0);
}

}  // namespace

void update_row(MonitorRow& row, const gyrocompass_Heading& heading, std::int64_t now_ns) {
  row.has_heading = true;
  row.heading_seen_ns = now_ns;
  row.state = state_name(heading.state);
  row.heading_deg = heading.heading_deg;
  row.heading_std_deg = heading.heading_std_rad * common::kDegPerRad;
  row.progress = heading.progress;
}

void update_row(MonitorRow& row, const gyrocompass_Health& health, std::int64_t now_ns) {
  row.has_health = true;
  row.health_seen_ns = now_ns;
  if (!row.has_heading) row.state = state_name(health.state);
  row.source_state = without_prefix(source_state_name(health.source_state), "SOURCE_");
  row.device_state = without_prefix(device_state_name(health.device_state), "DEVICE_");
  row.measured_rate_hz = health.measured_rate_hz;
  row.nominal_rate_hz = health.nominal_rate_hz;
  row.errors = health.crc_errors + health.parse_errors + health.io_errors + health.publish_errors;
  row.last_error = text(health.last_error);
  row.campaign_state = campaign_state_name(health.campaign_state);
  row.campaign_prompt = text(health.campaign_prompt);
  row.heading_readers = health.heading_readers;
  row.attitude_readers = health.attitude_readers;
  row.health_readers = health.health_readers;
  row.alignment_method = text(health.alignment_method);
  row.velocities_used = health.velocities_used;
  row.velocities_gated = health.velocities_gated;
  row.velocities_rejected = health.velocities_rejected;
  row.depths_used = health.depths_used;
  row.depths_gated = health.depths_gated;
  row.depths_rejected = health.depths_rejected;
}

void update_row(MonitorRow& row, const gyrocompass_Navigation& navigation, std::int64_t now_ns) {
  row.has_navigation = true;
  row.navigation_seen_ns = now_ns;
  row.velocity_aided = navigation.velocity_aided;
  row.depth_aided = navigation.depth_aided;
  const double* v = navigation.velocity_ned_m_s;
  row.speed_m_s = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  row.horizontal_m = std::hypot(navigation.position_ned_m[0], navigation.position_ned_m[1]);
  // var N + var E: elements (0, 0) and (1, 1) of the row-major 3x3.
  row.horizontal_sigma_m =
      std::sqrt(navigation.position_covariance_m2[0] + navigation.position_covariance_m2[4]);
}

std::string render_monitor(const MonitorRows& rows, std::uint32_t domain_id, std::int64_t now_ns,
                           bool tether) {
  std::string out = format("gyrocompass monitor: DDS domain %u%s, %zu gyrocompass(es)\n", domain_id,
                           tether ? " (tether profile)" : "", rows.size());
  out += header_of(kColumns) + '\n';
  if (rows.empty()) out += "(waiting for Heading or Health samples)\n";
  std::string errors;
  for (const auto& [id, row] : rows) {
    // pi rad (180 deg) is "no information" in Heading.heading_std_rad.
    const bool known = row.has_heading && row.heading_std_deg < 90.0;
    const std::int64_t seen = std::max(row.heading_seen_ns, row.health_seen_ns);
    const std::array<std::string, kColumns.size()> cells = {
        id,
        row.state,
        known ? format("%.2f +/- %.2f", row.heading_deg, row.heading_std_deg) : "-",
        progress_text(row),
        row.has_health ? row.source_state : "-",
        row.has_health ? row.device_state : "-",
        row.has_health ? format("%.0f/%.0f", row.measured_rate_hz, row.nominal_rate_hz) : "-",
        row.has_health ? format("%llu", static_cast<unsigned long long>(row.errors)) : "-",
        row.has_health
            ? format("%u/%u/%u", row.heading_readers, row.attitude_readers, row.health_readers)
            : "-",
        format("%.1f", static_cast<double>(now_ns - seen) / 1e9)};
    out += line_of(kColumns, cells) + '\n';
    if (!row.last_error.empty()) errors += "  " + id + ": " + row.last_error + '\n';
  }
  out +=
      "READERS = matched Heading/Attitude/Health readers; ERRORS = CRC + parse + I/O + publish\n";
  if (!errors.empty()) out += "last errors:\n" + errors;
  out += navigation_table(rows, now_ns);
  return out;
}

int run_monitor(const MonitorOptions& options, runtime::StopFlag& stop) {
  using namespace std::chrono;
  dds::Participant participant(options.domain_id);
  dds::Topic<gyrocompass_Heading> heading_topic(participant, kHeadingTopic);
  dds::Topic<gyrocompass_Health> health_topic(participant, kHealthTopic);
  dds::Reader<gyrocompass_Heading> headings(participant, heading_topic,
                                            latest_value_reader_qos(16, Ownership::kShared));
  dds::Reader<gyrocompass_Health> healths(participant, health_topic, status_reader_qos());
  dds::Topic<gyrocompass_Navigation> navigation_topic(participant, kNavigationTopic);
  dds::Reader<gyrocompass_Navigation> navigations(participant, navigation_topic,
                                                  latest_value_reader_qos(16, Ownership::kShared));

  MonitorRows rows;
  const auto period = duration_cast<nanoseconds>(duration<double>(options.refresh_s));
  const std::int64_t start = steady_ns();
  std::int64_t next_frame = start;
  while (!stop.stop_requested()) {
    const std::int64_t now = steady_ns();
    if (options.duration_s > 0.0 && static_cast<double>(now - start) / 1e9 >= options.duration_s) {
      break;
    }
    headings.take([&](const gyrocompass_Heading& h, const dds_sample_info_t&) {
      update_row(rows[text(h.sensor_id)], h, now);
    });
    healths.take([&](const gyrocompass_Health& h, const dds_sample_info_t&) {
      update_row(rows[text(h.sensor_id)], h, now);
    });
    navigations.take([&](const gyrocompass_Navigation& n, const dds_sample_info_t&) {
      update_row(rows[text(n.sensor_id)], n, now);
    });
    if (now >= next_frame) {
      const std::string frame = render_monitor(rows, options.domain_id, now, options.tether);
      // Clear the screen and home the cursor, then the frame: one write, no flicker of parts.
      const std::string out = options.ansi ? "\x1b[H\x1b[2J" + frame : frame + '\n';
      std::fwrite(out.data(), 1, out.size(), stdout);
      std::fflush(stdout);
      next_frame += period.count();
      if (next_frame <= now) next_frame = now + period.count();
    }
    // Sleep until data or 50 ms, whichever comes first.
    (void)headings.wait(milliseconds(50));
  }
  return 0;
}

}  // namespace gyrocompass::component
