// JSON lines printed by `gyrocompass echo`.

#include "gyrocompass/component/message_json.hpp"

#include <gtest/gtest.h>

#include <string>

namespace gyrocompass::component {
namespace {

TEST(MessageJson, HeadingHasIdlFieldNamesAndEnumNames) {
  std::string id = "imu-7";
  gyrocompass_Heading msg{};
  msg.sensor_id = id.data();
  msg.stamp = {12, 34};
  msg.state = gyrocompass_MOTION_DETECTED;
  msg.heading_deg = 123.4;
  msg.samples = 5;
  const nlohmann::json j = to_json(msg);
  EXPECT_EQ(j.at("sensor_id"), "imu-7");
  EXPECT_EQ(j.at("state"), "MOTION_DETECTED");
  EXPECT_EQ(j.at("stamp").at("sec"), 12);
  EXPECT_EQ(j.at("stamp").at("nanosec"), 34);
  EXPECT_DOUBLE_EQ(j.at("heading_deg").get<double>(), 123.4);
  EXPECT_EQ(j.at("samples"), 5);
  for (const char* key : {"heading_rad", "heading_std_rad", "progress", "averaging_time_s",
                          "window_s", "motion_restarts", "latitude_deg"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
}

TEST(MessageJson, AttitudeCovarianceIsAnArrayOfNine) {
  gyrocompass_Attitude msg{};
  msg.covariance_rpy_rad2[8] = 1.5;
  const nlohmann::json j = to_json(msg);
  EXPECT_EQ(j.at("sensor_id"), "");  // a null string prints as empty
  ASSERT_EQ(j.at("covariance_rpy_rad2").size(), 9U);
  EXPECT_DOUBLE_EQ(j.at("covariance_rpy_rad2")[8].get<double>(), 1.5);
  for (const char* key :
       {"q_nb_w", "q_nb_x", "q_nb_y", "q_nb_z", "roll_rad", "pitch_rad", "yaw_rad", "state"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
}

TEST(MessageJson, NavigationVelocityAndDepthPrintEveryField) {
  gyrocompass_Navigation nav{};
  nav.state = gyrocompass_NAVIGATING;
  nav.velocity_aided = true;
  nav.velocity_ned_m_s[1] = 1.25;
  nav.velocity_covariance_m2_s2[4] = 4e-4;
  nav.position_ned_m[2] = -3.5;
  nav.position_covariance_m2[8] = 0.25;
  nav.distance_m = 12.0;
  const nlohmann::json n = to_json(nav);
  EXPECT_EQ(n.size(), 10U);  // every field of struct Navigation
  EXPECT_EQ(n.at("state"), "NAVIGATING");
  EXPECT_EQ(n.at("velocity_aided"), true);
  EXPECT_EQ(n.at("depth_aided"), false);
  ASSERT_EQ(n.at("velocity_ned_m_s").size(), 3U);
  EXPECT_EQ(n.at("velocity_ned_m_s")[1], 1.25);
  ASSERT_EQ(n.at("velocity_covariance_m2_s2").size(), 9U);
  EXPECT_EQ(n.at("velocity_covariance_m2_s2")[4], 4e-4);
  EXPECT_EQ(n.at("position_ned_m")[2], -3.5);
  ASSERT_EQ(n.at("position_covariance_m2").size(), 9U);
  EXPECT_EQ(n.at("position_covariance_m2")[8], 0.25);
  EXPECT_EQ(n.at("distance_m"), 12.0);

  gyrocompass_Velocity v{};
  v.valid = true;
  v.velocity_dvl_m_s[0] = 0.5;
  v.sigma_m_s[2] = 0.02;
  const nlohmann::json vj = to_json(v);
  EXPECT_EQ(vj.size(), 6U);
  EXPECT_EQ(vj.at("valid"), true);
  EXPECT_EQ(vj.at("velocity_dvl_m_s")[0], 0.5);
  EXPECT_EQ(vj.at("sigma_m_s")[2], 0.02);
  EXPECT_EQ(vj.at("source"), "");

  gyrocompass_Depth d{};
  d.depth_m = 812.5;
  d.sigma_m = 0.3;
  const nlohmann::json dj = to_json(d);
  EXPECT_EQ(dj.size(), 6U);
  EXPECT_EQ(dj.at("valid"), false);
  EXPECT_EQ(dj.at("depth_m"), 812.5);
  EXPECT_EQ(dj.at("sigma_m"), 0.3);
}

TEST(MessageJson, HealthImuSampleAndCalibrationPrintEveryField) {
  gyrocompass_Health health{};
  health.source_state = gyrocompass_SOURCE_STALLED;
  health.axis_invalid[5] = 9;
  const nlohmann::json h = to_json(health);
  EXPECT_EQ(h.at("source_state"), "SOURCE_STALLED");
  EXPECT_EQ(h.at("axis_invalid")[5], 9);
  EXPECT_EQ(h.size(), 77U);  // every field of struct Health in idl/gyrocompass.idl
  EXPECT_EQ(h.at("north_finding"), "");
  EXPECT_EQ(h.at("alignment_method"), "");

  gyrocompass_ImuSample imu{};
  imu.status = 0x77;
  imu.sequence = 127;
  const nlohmann::json i = to_json(imu);
  EXPECT_EQ(i.at("status"), 0x77);
  EXPECT_EQ(i.at("sequence"), 127);
  EXPECT_EQ(i.at("gyro_rad_s").size(), 3U);

  std::string method = "config";
  gyrocompass_Calibration cal{};
  cal.method = method.data();
  cal.poses = 12;
  const nlohmann::json c = to_json(cal);
  EXPECT_EQ(c.at("method"), "config");
  EXPECT_EQ(c.at("poses"), 12);
  EXPECT_EQ(c.at("accel_bias_std_m_s2").size(), 3U);
}

}  // namespace
}  // namespace gyrocompass::component
