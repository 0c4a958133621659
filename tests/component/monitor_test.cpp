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

TEST(MonitorScreen, SaysWhatItWaitsFor) {
  const std::string screen = render_monitor({}, 3, 0, true);
  EXPECT_NE(screen.find("(tether profile)"), std::string::npos) << screen;
  EXPECT_NE(screen.find("waiting for Heading or Health"), std::string::npos) << screen;
}

}  // namespace
}  // namespace gyrocompass::component
