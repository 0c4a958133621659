// The ROS 2 mirror without Fast DDS: the message conversion on known attitudes and rates, and
// the DDS names (topic rt/<ns>/..., rmw type names, keyless) seen by a Cyclone reader.
// Domain 183.

#include "gyrocompass/component/ros2_mirror.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "gyrocompass/component/attitude_message.hpp"
#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/reader.hpp"
#include "gyrocompass/component/dds/topic.hpp"
#include "gyrocompass/component/heading_message.hpp"
#include "gyrocompass/component/ros2_imu_message.hpp"
#include "gyrocompass/component/ros2_types.hpp"
#include "gyrocompass/component/topic_qos.hpp"
#include "gyrocompass/config/config.hpp"
#include "gyrocompass/estimator/alignment/triad.hpp"
#include "support/dds_test_config.hpp"

namespace gyrocompass::component {
namespace {

using namespace std::chrono_literals;
constexpr double kPi = std::numbers::pi;
constexpr double kRadPerDeg = kPi / 180.0;
constexpr std::uint32_t kMirrorDomain = gyrocompass::test::domains::kRos2Mirror;

gyrocompass_Attitude level_attitude(double heading_deg) {
  gyrocompass_Attitude a{};
  a.stamp = {.sec = 1700000000, .nanosec = 250000000};
  const Eigen::Quaterniond q(estimator::rotation_from_euler(0.0, 0.0, heading_deg * kRadPerDeg));
  a.q_nb_w = q.w();
  a.q_nb_x = q.x();
  a.q_nb_y = q.y();
  a.q_nb_z = q.z();
  const double cov[9] = {1e-6, 2e-7, 3e-7, 2e-7, 2e-6, 4e-7, 3e-7, 4e-7, 1e-4};
  for (int k = 0; k < 9; ++k) a.covariance_rpy_rad2[k] = cov[k];
  return a;
}

TEST(Ros2ImuMessage, HeadingNorthLevelIsRosYawNinetyDegreesInImuLink) {
  // GIVEN a level IMU heading north that measures a rate about x and z and a specific force along
  // -z (up)
  const Eigen::Vector3d gyro_frd(5e-5, 0.0, -5.5e-5);
  const Eigen::Vector3d accel_frd(0.0, 0.0, -7.5);  // any magnitude, only the axis matters
  // WHEN converted
  const sensor_msgs_msg_dds__Imu_ imu = make_ros2_imu(level_attitude(0.0), gyro_frd, accel_frd);
  // THEN the orientation is a quarter turn about ENU z (nose north = 90 deg from east)
  EXPECT_NEAR(imu.orientation.w, std::cos(kPi / 4.0), 1e-12);
  EXPECT_NEAR(imu.orientation.z, std::sin(kPi / 4.0), 1e-12);
  EXPECT_NEAR(imu.orientation.x, 0.0, 1e-12);
  EXPECT_NEAR(imu.orientation.y, 0.0, 1e-12);
  // and the vectors are in FLU: up reads +g, the vertical earth rate points up
  EXPECT_DOUBLE_EQ(imu.linear_acceleration.z, 7.5);
  EXPECT_DOUBLE_EQ(imu.angular_velocity.x, 5e-5);
  EXPECT_DOUBLE_EQ(imu.angular_velocity.z, 5.5e-5);
  // and the header carries the stamp and imu_link
  EXPECT_EQ(imu.header.stamp.sec, 1700000000);
  EXPECT_EQ(imu.header.stamp.nanosec, 250000000U);
  EXPECT_STREQ(imu.header.frame_id, "imu_link");
  // and the covariance keeps variances, flips cov(roll, pitch) and cov(roll, yaw)
  EXPECT_DOUBLE_EQ(imu.orientation_covariance[0], 1e-6);
  EXPECT_DOUBLE_EQ(imu.orientation_covariance[8], 1e-4);
  EXPECT_DOUBLE_EQ(imu.orientation_covariance[1], -2e-7);
  EXPECT_DOUBLE_EQ(imu.orientation_covariance[2], -3e-7);
  EXPECT_DOUBLE_EQ(imu.orientation_covariance[5], 4e-7);
  EXPECT_DOUBLE_EQ(imu.angular_velocity_covariance[0], -1.0);
  EXPECT_DOUBLE_EQ(imu.linear_acceleration_covariance[0], -1.0);
}

TEST(Ros2ImuMessage, HeadingEastLevelIsTheIdentity) {
  const sensor_msgs_msg_dds__Imu_ imu =
      make_ros2_imu(level_attitude(90.0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_NEAR(imu.orientation.w, 1.0, 1e-12);
  EXPECT_NEAR(std::hypot(imu.orientation.x, imu.orientation.y, imu.orientation.z), 0.0, 1e-12);
}

TEST(Ros2ImuMessage, PeriodMeanAveragesEachPeriodAndKeepsTheLastWhenEmpty) {
  PeriodMean mean;
  mean.add({1.0, 2.0, 3.0}, {4.0, 5.0, 6.0});
  mean.add({3.0, 4.0, 5.0}, {6.0, 7.0, 8.0});
  mean.close_period();
  EXPECT_EQ(mean.samples(), 2U);
  EXPECT_TRUE(mean.gyro_mean_rad_s().isApprox(Eigen::Vector3d(2.0, 3.0, 4.0)));
  EXPECT_TRUE(mean.accel_mean_m_s2().isApprox(Eigen::Vector3d(5.0, 6.0, 7.0)));
  mean.close_period();  // nothing added
  EXPECT_EQ(mean.samples(), 0U);
  EXPECT_TRUE(mean.gyro_mean_rad_s().isApprox(Eigen::Vector3d(2.0, 3.0, 4.0)));
  mean.add({-1.0, 0.0, 1.0}, {0.0, 0.0, 0.0});
  mean.close_period();
  EXPECT_TRUE(mean.gyro_mean_rad_s().isApprox(Eigen::Vector3d(-1.0, 0.0, 1.0)));
}

TEST(Ros2Mirror, WritesRmwNamedKeylessTopicsWithBiasCorrectedMeans) {
  test::use_loopback_dds_config();
  // GIVEN a mirror on namespace "auv7" with a gyro bias of 1e-6 rad/s on x, and Cyclone readers
  dds::Participant participant(kMirrorDomain);
  Ros2Mirror mirror(participant, "auv7", Eigen::Vector3d(1e-6, 0.0, 0.0), Eigen::Vector3d::Zero());
  dds::Topic<sensor_msgs_msg_dds__Imu_> imu_topic(participant, "rt/auv7/imu/data");
  dds::Topic<std_msgs_msg_dds__Float64_> heading_topic(participant, "rt/auv7/heading");
  dds::Reader<sensor_msgs_msg_dds__Imu_> imu_reader(participant, imu_topic,
                                                    latest_value_reader_qos(10));
  dds::Reader<std_msgs_msg_dds__Float64_> heading_reader(participant, heading_topic,
                                                         latest_value_reader_qos(10));
  // the rmw type names, keyless
  EXPECT_STREQ(dds::TypeSupport<sensor_msgs_msg_dds__Imu_>::descriptor().m_typename,
               "sensor_msgs::msg::dds_::Imu_");
  EXPECT_STREQ(dds::TypeSupport<std_msgs_msg_dds__Float64_>::descriptor().m_typename,
               "std_msgs::msg::dds_::Float64_");
  EXPECT_EQ(dds::TypeSupport<sensor_msgs_msg_dds__Imu_>::descriptor().m_nkeys, 0U);
  EXPECT_EQ(ros2_imu_topic("auv7"), "rt/auv7/imu/data");

  // WHEN two measurements go in and one period is published
  estimator::ImuMeasurement m;
  m.gyro_rad_s = {3e-6, 0.0, 0.0};
  m.accel_m_s2 = {0.0, 0.0, -9.0};
  mirror.add(m);
  m.gyro_rad_s = {5e-6, 0.0, 0.0};
  m.accel_m_s2 = {0.0, 0.0, -11.0};
  mirror.add(m);
  gyrocompass_Heading heading{};
  heading.heading_rad = 1.25;
  std::vector<sensor_msgs_msg_dds__Imu_> imus;
  std::vector<double> headings;
  for (int i = 0; i < 100 && (imus.empty() || headings.empty()); ++i) {
    if (imu_reader.matched_writers() > 0 && i % 10 == 0) mirror.publish(heading, level_attitude(0));
    static_cast<void>(imu_reader.wait(20ms));
    imu_reader.take([&](const sensor_msgs_msg_dds__Imu_& s, const dds_sample_info_t&) {
      sensor_msgs_msg_dds__Imu_ copy = s;
      copy.header.frame_id = nullptr;
      imus.push_back(copy);
    });
    heading_reader.take([&](const std_msgs_msg_dds__Float64_& s, const dds_sample_info_t&) {
      headings.push_back(s.data);
    });
  }
  // THEN the Imu carries the bias-corrected means in FLU and the heading its value
  ASSERT_FALSE(imus.empty());
  ASSERT_FALSE(headings.empty());
  EXPECT_NEAR(imus.front().angular_velocity.x, 3e-6, 1e-18);
  EXPECT_NEAR(imus.front().linear_acceleration.z, 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(headings.front(), 1.25);
  EXPECT_EQ(mirror.publish_errors(), 0U);
}

TEST(Ros2Mirror, NamespaceWithLeadingOrDoubleSlashIsRefusedNamingTheKey) {
  test::use_loopback_dds_config();
  dds::Participant participant(kMirrorDomain);
  for (const std::string bad : {"/auv1", "auv1/", "fleet//auv1"}) {
    try {
      Ros2Mirror mirror(participant, bad, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
      ADD_FAILURE() << "accepted " << bad;
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("ros2.namespace"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(
      Ros2Mirror(participant, "fleet/auv1", Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()));
}

}  // namespace
}  // namespace gyrocompass::component
