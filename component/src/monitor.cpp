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

std::string line_of(const std::array<std::string, kColumns.size()>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i > 0) line += ' ';
    line += cells[i];
    if (i + 1 < cells.size() && cells[i].size() < kColumns[i].width) {
      line.append(kColumns[i].width - cells[i].size(), ' ');
    }
  }
  return line;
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
}

std::string render_monitor(const MonitorRows& rows, std::uint32_t domain_id, std::int64_t now_ns,
                           bool tether) {
  std::string out = format("gyrocompass monitor: DDS domain %u%s, %zu gyrocompass(es)\n", domain_id,
                           tether ? " (tether profile)" : "", rows.size());
  std::array<std::string, kColumns.size()> header;
  for (std::size_t i = 0; i < kColumns.size(); ++i) header[i] = kColumns[i].header;
  out += line_of(header) + '\n';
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
    out += line_of(cells) + '\n';
    if (!row.last_error.empty()) errors += "  " + id + ": " + row.last_error + '\n';
  }
  out +=
      "READERS = matched Heading/Attitude/Health readers; ERRORS = CRC + parse + I/O + publish\n";
  if (!errors.empty()) out += "last errors:\n" + errors;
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
