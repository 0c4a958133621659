// The monitor screen (monitor.hpp) from rows built of IDL samples, without DDS or a terminal.

#include "gyrocompass/component/monitor.hpp"

#include <gtest/gtest.h>

#include <string>

namespace gyrocompass::component {
namespace {

TEST(MonitorScreen, OneLinePerSensorWithItsColumns) {
  MonitorRows rows;
  gyrocompass_Heading h{};
  h.state = gyrocompass_ALIGNED;
  h.heading_deg = 77.7;
  h.heading_std_rad = 0.5 * 3.14159265358979 / 180.0;
  h.progress = 1.0;
  update_row(rows["gc-b"], h, 1'000'000'000);
  gyrocompass_Health health{};
  health.state = gyrocompass_COLLECTING;
  health.source_state = gyrocompass_SOURCE_OK;
  health.device_state = gyrocompass_DEVICE_NOT_APPLICABLE;
  health.measured_rate_hz = 999.6;
  health.nominal_rate_hz = 1000.0;
  health.io_errors = 2;
  health.crc_errors = 1;
  health.heading_readers = 3;
  health.attitude_readers = 2;
  health.health_readers = 1;
  char error[] = "read failed";
  health.last_error = error;
  update_row(rows["gc-a"], health, 1'500'000'000);
  const std::string screen = render_monitor(rows, 7, 2'000'000'000, false);
  EXPECT_NE(screen.find("DDS domain 7, 2 gyrocompass(es)"), std::string::npos) << screen;
  const auto a = screen.find("gc-a ");
  const auto b = screen.find("gc-b ");
  ASSERT_NE(a, std::string::npos) << screen;
  ASSERT_NE(b, std::string::npos) << screen;
  EXPECT_LT(a, b) << "sorted by sensor_id";
  const std::string line_b = screen.substr(b, screen.find('\n', b) - b);
  EXPECT_NE(line_b.find("ALIGNED"), std::string::npos) << line_b;
  EXPECT_NE(line_b.find("77.70 +/- 0.50"), std::string::npos) << line_b;
  EXPECT_NE(line_b.find("100%"), std::string::npos) << line_b;
  const std::string line_a = screen.substr(a, screen.find('\n', a) - a);
  EXPECT_NE(line_a.find("COLLECTING"), std::string::npos) << line_a;
  EXPECT_NE(line_a.find(" OK "), std::string::npos) << line_a;
  EXPECT_NE(line_a.find("NOT_APPLICABLE"), std::string::npos) << line_a;
  EXPECT_NE(line_a.find("1000/1000"), std::string::npos) << line_a;
  EXPECT_NE(line_a.find(" 3 "), std::string::npos) << line_a;
  EXPECT_NE(line_a.find("3/2/1"), std::string::npos) << line_a;
  EXPECT_NE(line_a.find("0.5"), std::string::npos) << "age 0.5 s: " << line_a;
  EXPECT_NE(screen.find("gc-a: read failed"), std::string::npos) << screen;
  // Columns line up: every row's STATE starts where the header's does.
  const auto header = screen.find("SENSOR_ID");
  const auto state_col = screen.find("STATE", header) - header;
  EXPECT_EQ(line_a.find("COLLECTING"), state_col) << screen;
  EXPECT_EQ(line_b.find("ALIGNED"), state_col) << screen;
}

TEST(MonitorScreen, NavigationTableShowsAidingSpeedHorizontalPositionAndTheAidingCounters) {
  MonitorRows rows;
  // gc-nav: a Navigation sample (velocity (3, -4, 12) m/s: speed 13; position (6, -8, 30) m:
  // 10 m horizontally from the start; var N 9, var E 16 m^2: sqrt(9 + 16) = 5 m) and a Health
  // with the aiding counters
  gyrocompass_Navigation n{};
  n.velocity_aided = true;
  n.depth_aided = false;
  n.velocity_ned_m_s[0] = 3.0;
  n.velocity_ned_m_s[1] = -4.0;
  n.velocity_ned_m_s[2] = 12.0;
  n.position_ned_m[0] = 6.0;
  n.position_ned_m[1] = -8.0;
  n.position_ned_m[2] = 30.0;
  n.position_covariance_m2[0] = 9.0;
  n.position_covariance_m2[4] = 16.0;
  n.position_covariance_m2[8] = 1e6;  // the down variance is not part of the horizontal sigma
  update_row(rows["gc-nav"], n, 1'000'000'000);
  gyrocompass_Health health{};
  char filter[] = "filter";
  health.alignment_method = filter;
  health.velocities_used = 120;
  health.velocities_gated = 3;
  health.velocities_rejected = 2;
  health.depths_used = 50;
  health.depths_gated = 0;
  health.depths_rejected = 1;
  update_row(rows["gc-nav"], health, 1'000'000'000);
  // gc-filter: the filter, no Navigation yet; gc-triad: triad, never in the navigation table
  update_row(rows["gc-filter"], health, 1'000'000'000);
  char triad[] = "triad";
  health.alignment_method = triad;
  update_row(rows["gc-triad"], health, 1'000'000'000);

  const std::string screen = render_monitor(rows, 7, 3'500'000'000, false);
  const auto header = screen.find("\nNAVIGATION ");
  ASSERT_NE(header, std::string::npos) << screen;
  const std::string table = screen.substr(header + 1);
  const auto nav = table.find("gc-nav ");
  ASSERT_NE(nav, std::string::npos) << screen;
  const std::string line = table.substr(nav, table.find('\n', nav) - nav);
  // Each value under its header.
  const auto at = [&](const char* column) { return table.find(column); };
  EXPECT_EQ(line.find("yes"), at("DVL_AIDED")) << screen;
  EXPECT_EQ(line.find("no"), at("DEPTH_AIDED")) << screen;
  EXPECT_EQ(line.find("13.00"), at("SPEED_M_S")) << screen;
  EXPECT_EQ(line.find("10.00 +/- 5.00"), at("HORIZONTAL_M")) << screen;
  EXPECT_EQ(line.find("120/3/2"), at("DVL_USED/GATED/REJ")) << screen;
  EXPECT_EQ(line.find("50/0/1"), at("DEPTH_USED/GATED/REJ")) << screen;
  EXPECT_EQ(line.find("2.5"), at("AGE_S")) << "age 2.5 s: " << screen;
  // The filter without Navigation: dashes, but its counters.
  const auto filt = table.find("gc-filter ");
  ASSERT_NE(filt, std::string::npos) << screen;
  const std::string filter_line = table.substr(filt, table.find('\n', filt) - filt);
  EXPECT_EQ(filter_line.substr(at("DVL_AIDED"), 2), "- ") << screen;
  EXPECT_EQ(filter_line.substr(at("SPEED_M_S"), 2), "- ") << screen;
  EXPECT_EQ(filter_line.find("120/3/2"), at("DVL_USED/GATED/REJ")) << screen;
  EXPECT_EQ(table.find("gc-triad"), std::string::npos) << screen;
  // The main table still lists all three.
  EXPECT_NE(screen.find("3 gyrocompass(es)"), std::string::npos) << screen;
  EXPECT_LT(screen.find("gc-triad "), header) << screen;
}

TEST(MonitorScreen, NoNavigationTableWithoutTheFilter) {
  MonitorRows rows;
  gyrocompass_Health health{};
  char triad[] = "triad";
  health.alignment_method = triad;
  update_row(rows["gc-a"], health, 0);
  EXPECT_EQ(render_monitor(rows, 1, 0, false).find("NAVIGATION"), std::string::npos);
}

TEST(MonitorScreen, SaysWhatItWaitsFor) {
  const std::string screen = render_monitor({}, 3, 0, true);
  EXPECT_NE(screen.find("(tether profile)"), std::string::npos) << screen;
  EXPECT_NE(screen.find("waiting for Heading or Health"), std::string::npos) << screen;
}

}  // namespace
}  // namespace gyrocompass::component
