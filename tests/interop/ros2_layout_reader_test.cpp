// A ROS 2 node's view of gyrocompass's ROS 2 mirror, without ROS 2 installed: Fast DDS readers
// whose types are written from the ROS 2 message definitions (ros2/: sensor_msgs/msg/Imu and
// std_msgs/msg/Float64 as C++ structs, encoded member by member with Fast CDR, registered under
// the rmw names derived from the ROS names), with the QoS of ROS 2's "sensor data" and "default"
// profiles. Nothing on the reading side comes from idl/ros2/ros2_messages.idl. The values are
// checked against the simulation truth in ROS conventions (REP 103: ENU world, FLU body) and
// against gyrocompass's own Attitude and Heading of the same stamp. Domain 232.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "fastdds_participant.hpp"
#include "fastdds_reader.hpp"
#include "gyrocompass/estimator/alignment/triad.hpp"
#include "gyrocompass/estimator/earth_model.hpp"
#include "gyrocompass/estimator/ros_frames.hpp"
#include "gyrocompassPubSubTypes.h"
#include "interop_wait.hpp"
#include "ros2/rmw_names.hpp"
#include "ros2/ros2_type_support.hpp"
#include "support/child_process.hpp"
#include "support/dds_test_config.hpp"

namespace gyrocompass {
namespace {

using namespace std::chrono_literals;
namespace ros2 = test::ros2;
using Attitude = ::gyrocompass::Attitude;
using Heading = ::gyrocompass::Heading;

const std::string kExe = GYROCOMPASS_EXE;
constexpr std::uint32_t kRosLayoutDomain = 232;
constexpr double kPi = std::numbers::pi;
constexpr double kRadPerDeg = kPi / 180.0;

// The simulation: static at heading 123.4, pitch 5 (nose up), roll -3 deg, 49 deg N, 2x real
// time, 10 s window. In ROS conventions (REP 103, ENU/FLU): yaw = 90 - heading = -33.4 deg
// (counter-clockwise from east), pitch = -5 deg (nose up is negative about y left), roll = -3 deg.
constexpr double kHeadingDeg = 123.4;
constexpr double kPitchDeg = 5.0;
constexpr double kRollDeg = -3.0;
const std::string kSimSource =
    "sim://?heading=123.4&pitch=5&roll=-3&lat=49&seed=9&duration=14&speed=2";
const std::string kRosNamespace = "rov3/nav";

double angle_diff_deg(double a_deg, double b_deg) {
  return std::abs(std::remainder(a_deg - b_deg, 360.0));
}

/// ROS roll, pitch, yaw [rad] of an orientation: R = Rz(yaw) Ry(pitch) Rx(roll) (tf2's RPY).
Eigen::Vector3d ros_rpy(const Eigen::Matrix3d& R) {
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
          std::atan2(R(1, 0), R(0, 0))};
}

/// A body-frame vector from FRD (gyrocompass) to FLU (ROS): y and z change sign.
Eigen::Vector3d flu(const Eigen::Vector3d& frd) { return {frd.x(), -frd.y(), -frd.z()}; }

class Ros2LayoutReader : public ::testing::Test {
 protected:
  void SetUp() override { test::use_loopback_dds_config(); }
};

TEST(Ros2RmwNames, RosNamesMapToTheDdsNamesRmwUses) {
  EXPECT_EQ(ros2::dds_topic_name("/rov3/nav/imu/data"), "rt/rov3/nav/imu/data");
  EXPECT_EQ(ros2::dds_type_name("sensor_msgs/msg/Imu"), "sensor_msgs::msg::dds_::Imu_");
  EXPECT_EQ(ros2::dds_type_name("std_msgs/msg/Float64"), "std_msgs::msg::dds_::Float64_");
  EXPECT_THROW(static_cast<void>(ros2::dds_topic_name("imu/data")), std::invalid_argument);
  EXPECT_THROW(static_cast<void>(ros2::dds_type_name("sensor_msgs/Imu")), std::invalid_argument);
}

TEST_F(Ros2LayoutReader, ReadsTheMirrorWithTypesWrittenFromTheRosMessageDefinitions) {
  // GIVEN a "ROS 2 node" subscribing /rov3/nav/imu/data (sensor_msgs/msg/Imu, sensor data QoS:
  // BEST_EFFORT, KEEP_LAST 5) and /rov3/nav/heading (std_msgs/msg/Float64, default QoS:
  // RELIABLE, KEEP_LAST 10), and gyrocompass's own Attitude and Heading for comparison
  test::FastDdsParticipant participant(kRosLayoutDomain);
  test::FastDdsReader<ros2::ImuTypeSupport> imu_reader(
      participant, ros2::dds_topic_name("/" + kRosNamespace + "/imu/data"),
      test::ReaderQos::best_effort(5));
  test::FastDdsReader<ros2::Float64TypeSupport> ros_heading_reader(
      participant, ros2::dds_topic_name("/" + kRosNamespace + "/heading"),
      test::ReaderQos::reliable_volatile(10));
  test::FastDdsReader<::gyrocompass::AttitudePubSubType> attitude_reader(participant,
                                                                         "gyrocompass/Attitude");
  test::FastDdsReader<::gyrocompass::HeadingPubSubType> heading_reader(participant,
                                                                       "gyrocompass/Heading");
  EXPECT_EQ(imu_reader.type_name(), "sensor_msgs::msg::dds_::Imu_");
  EXPECT_EQ(ros_heading_reader.type_name(), "std_msgs::msg::dds_::Float64_");
  const std::string id = test::unique_sensor_id("ros2-layout");

  // WHEN gyrocompass runs with the mirror on, namespace rov3/nav
  std::vector<ros2::Imu> imus;
  std::vector<ros2::Float64> ros_headings;
  std::vector<Attitude> attitudes;
  std::vector<Heading> headings;
  auto drain = [&] {
    imu_reader.drain(imus, 50ms);
    ros_heading_reader.drain(ros_headings, 0ms);
    attitude_reader.drain(attitudes, 0ms);
    heading_reader.drain(headings, 0ms);
  };
  test::ChildProcess run({kExe, "run", "--method", "triad", "--source", kSimSource, "--domain",
                          std::to_string(kRosLayoutDomain), "--sensor-id", id, "--lat", "49",
                          "--window", "10", "--set", "ros2.enabled=true", "--set",
                          "ros2.namespace=" + kRosNamespace});
  const auto until = std::chrono::steady_clock::now() + 120s;
  while (run.running() && std::chrono::steady_clock::now() < until) drain();
  const std::optional<int> code = run.wait_for(10s);
  ASSERT_TRUE(code.has_value()) << "gyrocompass run did not end within 120 s";
  EXPECT_EQ(*code, 0) << run.stderr_text();
  for (int i = 0; i < 20; ++i) drain();
  std::erase_if(attitudes, [&](const Attitude& a) { return a.sensor_id() != id; });
  std::erase_if(headings, [&](const Heading& h) { return h.sensor_id() != id; });
  // (the mirror topics are keyless: no sensor_id; this domain is this test's alone)
  ASSERT_GE(imus.size(), 20U) << run.stderr_text();
  ASSERT_FALSE(ros_headings.empty()) << run.stderr_text();
  ASSERT_FALSE(attitudes.empty()) << run.stderr_text();
  ASSERT_FALSE(headings.empty()) << run.stderr_text();

  // THEN every Imu is in imu_link, with a unit quaternion and rates/accelerations "not provided"
  // covariances, and pairs with the Attitude of its stamp: the same rotation in ENU/FLU, the
  // (roll, pitch, yaw) covariance with the signs of J = diag(1, -1, -1)
  std::map<std::int64_t, Attitude> attitude_by_stamp;
  for (const Attitude& a : attitudes) {
    attitude_by_stamp[test::stamp_ns(a.stamp().sec(), a.stamp().nanosec())] = a;
  }
  const Eigen::Matrix3d R_nb = estimator::rotation_from_euler(
      kRollDeg * kRadPerDeg, kPitchDeg * kRadPerDeg, kHeadingDeg * kRadPerDeg);
  const estimator::EarthModel earth(49.0, 0.0);
  const Eigen::Vector3d omega_flu = flu(R_nb.transpose() * earth.omega_ie_n_rad_s());
  const Eigen::Vector3d f_flu = flu(R_nb.transpose() * -earth.gravity_n_m_s2());
  Eigen::Vector3d omega_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d f_sum = Eigen::Vector3d::Zero();
  std::size_t paired = 0;
  for (const ros2::Imu& imu : imus) {
    EXPECT_EQ(imu.header.frame_id, "imu_link");
    const Eigen::Quaterniond q(imu.orientation.w, imu.orientation.x, imu.orientation.y,
                               imu.orientation.z);
    EXPECT_NEAR(q.norm(), 1.0, 1e-9);
    EXPECT_EQ(imu.angular_velocity_covariance[0], -1.0);
    EXPECT_EQ(imu.linear_acceleration_covariance[0], -1.0);
    omega_sum +=
        Eigen::Vector3d(imu.angular_velocity.x, imu.angular_velocity.y, imu.angular_velocity.z);
    f_sum += Eigen::Vector3d(imu.linear_acceleration.x, imu.linear_acceleration.y,
                             imu.linear_acceleration.z);
    const auto it =
        attitude_by_stamp.find(test::stamp_ns(imu.header.stamp.sec, imu.header.stamp.nanosec));
    if (it == attitude_by_stamp.end()) continue;
    ++paired;
    const Attitude& a = it->second;
    const Eigen::Quaterniond q_nb(a.q_nb_w(), a.q_nb_x(), a.q_nb_y(), a.q_nb_z());
    EXPECT_LT(
        (q.toRotationMatrix() - estimator::R_enu_flu_from_R_nb(q_nb.toRotationMatrix())).norm(),
        1e-9);
    const std::array<double, 9>& c = a.covariance_rpy_rad2();
    const std::array<double, 9>& r = imu.orientation_covariance;
    const double sign[9] = {1, -1, -1, -1, 1, 1, -1, 1, 1};
    for (int k = 0; k < 9; ++k) {
      EXPECT_NEAR(r[k], sign[k] * c[k], 1e-12 + 1e-9 * std::abs(c[k])) << "element " << k;
    }
  }
  EXPECT_GT(paired, 10U);

  // AND the last orientation is the truth in ROS angles: yaw 90 - 123.4 deg within 3 sigma,
  // pitch -5 deg, roll -3 deg
  const ros2::Imu& last = imus.back();
  const Eigen::Quaterniond q_last(last.orientation.w, last.orientation.x, last.orientation.y,
                                  last.orientation.z);
  const Eigen::Vector3d rpy_deg = ros_rpy(q_last.toRotationMatrix()) / kRadPerDeg;
  const double yaw_sigma_deg = std::sqrt(last.orientation_covariance[8]) / kRadPerDeg;
  EXPECT_LT(yaw_sigma_deg, 2.0);
  EXPECT_LT(angle_diff_deg(rpy_deg.z(), 90.0 - kHeadingDeg), 3.0 * yaw_sigma_deg) << rpy_deg.z();
  EXPECT_NEAR(rpy_deg.y(), -kPitchDeg, 0.05);
  EXPECT_NEAR(rpy_deg.x(), kRollDeg, 0.05);
  // AND the mean rate and specific force are the earth rate and the reaction to gravity in FLU
  // (up reads +g); white noise of one 0.1 s mean: 1.1e-5 rad/s, 3.7e-3 m/s^2, checked to 5 sigma
  const double n = static_cast<double>(imus.size());
  EXPECT_GT(f_sum.z() / n, 9.7);
  EXPECT_LT((f_sum / n - f_flu).norm(), 5.0 * 3.7e-3 * std::sqrt(3.0 / n))
      << (f_sum / n).transpose();
  EXPECT_LT((omega_sum / n - omega_flu).norm(), 5.0 * 1.1e-5 * std::sqrt(3.0 / n))
      << (omega_sum / n).transpose() << " vs " << omega_flu.transpose();

  // AND the Float64 headings are the heading_rad of gyrocompass's Heading samples (both
  // RELIABLE over KEEP_LAST writers: a superseded sample may be missing on either side, the
  // final one never is), and the last is the truth (clockwise from north) within 3 sigma
  std::set<double> heading_values;
  for (const Heading& h : headings) heading_values.insert(h.heading_rad());
  std::size_t found = 0;
  for (const ros2::Float64& h : ros_headings) found += heading_values.count(h.data);
  EXPECT_GE(static_cast<double>(found), 0.8 * static_cast<double>(ros_headings.size()))
      << found << " of " << ros_headings.size();
  EXPECT_EQ(ros_headings.back().data, headings.back().heading_rad());
  EXPECT_LT(angle_diff_deg(ros_headings.back().data / kRadPerDeg, kHeadingDeg),
            3.0 * yaw_sigma_deg);
}

}  // namespace
}  // namespace gyrocompass
