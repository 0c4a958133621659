// Interoperability with Fast DDS 2.9 (ROS 2's default middleware): `gyrocompass run` (Cyclone
// DDS) publishes from the simulator, and a Fast DDS subscriber in this test, built from the
// project's own IDL by fastddsgen, checks what arrives against the simulation truth:
//   - gyrocompass/Heading and gyrocompass/Attitude (types gyrocompass::Heading, ::Attitude)
//   - the ROS 2 mirror: rt/<ns>/imu/data (sensor_msgs::msg::dds_::Imu_) and rt/<ns>/heading
//     (std_msgs::msg::dds_::Float64_), with ROS 2's topic prefix and type names.
// Domains 180-181 (docs: tests/interop/CMakeLists.txt); the Cyclone side uses the loopback
// configuration of tests/component.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include "fastdds_reader.hpp"
#include "gyrocompass/estimator/alignment/triad.hpp"
#include "gyrocompass/estimator/earth_model.hpp"
#include "gyrocompass/estimator/ros_frames.hpp"
#include "gyrocompassPubSubTypes.h"
#include "ros2_messagesPubSubTypes.h"
#include "support/child_process.hpp"
#include "support/dds_test_config.hpp"

namespace gyrocompass {
namespace {

using namespace std::chrono_literals;
using Heading = ::gyrocompass::Heading;
using Attitude = ::gyrocompass::Attitude;
using Imu = sensor_msgs::msg::dds_::Imu_;
using Float64 = std_msgs::msg::dds_::Float64_;

const std::string kExe = GYROCOMPASS_EXE;
constexpr double kPi = std::numbers::pi;
constexpr double kRadPerDeg = kPi / 180.0;

constexpr std::uint32_t kTopicsDomain = gyrocompass::test::domains::kInteropTopics;
constexpr std::uint32_t kRosMirrorDomain = gyrocompass::test::domains::kInteropRosMirror;

// The simulated IMU: static at heading 123.4, pitch 5, roll -3 deg, 49 deg N, no bias, run at
// 4x real time with a 10 s window (predicted sigma 0.76 deg * sqrt(30 / 10) = 1.3 deg).
constexpr double kHeadingDeg = 123.4;
constexpr double kPitchDeg = 5.0;
constexpr double kRollDeg = -3.0;
constexpr double kLatitudeDeg = 49.0;
const std::string kSimSource =
    "sim://?heading=123.4&pitch=5&roll=-3&lat=49&seed=5&duration=13&speed=4";

Eigen::Matrix3d R_nb_truth() {
  return estimator::rotation_from_euler(kRollDeg * kRadPerDeg, kPitchDeg * kRadPerDeg,
                                        kHeadingDeg * kRadPerDeg);
}

double heading_error_deg(double a_deg, double b_deg) {
  return std::abs(std::fmod(a_deg - b_deg + 540.0, 360.0) - 180.0);
}

double angle_between_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const double c = std::clamp(((a.transpose() * b).trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c) / kRadPerDeg;
}

std::int64_t stamp_ns(std::int32_t sec, std::uint32_t nanosec) {
  return static_cast<std::int64_t>(sec) * 1'000'000'000 + nanosec;
}

/// Runs `gyrocompass run` with `extra` arguments while `drain` collects; returns its exit code.
template <typename Drain>
int run_component(std::uint32_t domain, const std::vector<std::string>& extra, Drain&& drain,
                  std::string& stderr_text) {
  std::vector<std::string> args{kExe,       "run",      "--method", "triad",
                                "--source", kSimSource, "--domain", std::to_string(domain),
                                "--window", "10",       "--lat",    "49"};
  args.insert(args.end(), extra.begin(), extra.end());
  test::ChildProcess child(args);
  const auto deadline = std::chrono::steady_clock::now() + 40s;
  while (child.running() && std::chrono::steady_clock::now() < deadline) drain();
  const std::optional<int> code = child.wait_for(5s);
  for (int i = 0; i < 5; ++i) drain();
  stderr_text = child.stderr_text();
  return code.value_or(-1);
}

class FastDdsInterop : public ::testing::Test {
 protected:
  void SetUp() override { test::use_loopback_dds_config(); }
};

TEST_F(FastDdsInterop, FastDdsSubscriberReceivesHeadingAndAttitudeWithTheRightValues) {
  // GIVEN a Fast DDS subscriber of the generated gyrocompass types
  test::FastDdsParticipant participant(kTopicsDomain);
  test::FastDdsReader<::gyrocompass::HeadingPubSubType> heading_reader(participant,
                                                                       "gyrocompass/Heading");
  test::FastDdsReader<::gyrocompass::AttitudePubSubType> attitude_reader(participant,
                                                                         "gyrocompass/Attitude");
  EXPECT_EQ(heading_reader.type_name(), "gyrocompass::Heading");
  const std::string id = test::unique_sensor_id("fastdds");

  // WHEN gyrocompass runs on the simulator
  std::vector<Heading> headings;
  std::vector<Attitude> attitudes;
  std::string err;
  const int code = run_component(
      kTopicsDomain, {"--sensor-id", id},
      [&] {
        heading_reader.drain(headings, 50ms);
        attitude_reader.drain(attitudes, 0ms);
      },
      err);

  // THEN it exits cleanly, and Fast DDS decoded its samples
  EXPECT_EQ(code, 0) << err;
  std::erase_if(headings, [&](const Heading& h) { return h.sensor_id() != id; });
  std::erase_if(attitudes, [&](const Attitude& a) { return a.sensor_id() != id; });
  ASSERT_GE(headings.size(), 20U) << err;
  ASSERT_GE(attitudes.size(), 20U) << err;
  // and the last Heading is ALIGNED within 3 sigma of the truth, with a consistent sigma
  const Heading& last = headings.back();
  EXPECT_EQ(last.state(), ::gyrocompass::ALIGNED);
  const double sigma_deg = last.heading_std_rad() / kRadPerDeg;
  EXPECT_NEAR(sigma_deg, 0.76 * std::sqrt(3.0), 0.15);
  EXPECT_LT(heading_error_deg(last.heading_deg(), kHeadingDeg), 3.0 * sigma_deg)
      << last.heading_deg();
  EXPECT_NEAR(last.heading_rad() / kRadPerDeg, last.heading_deg(), 1e-9);
  EXPECT_DOUBLE_EQ(last.window_s(), 10.0);
  EXPECT_DOUBLE_EQ(last.latitude_deg(), kLatitudeDeg);
  EXPECT_NEAR(last.progress(), 1.0, 1e-9);
  // and every Attitude has a unit quaternion equal to the rotation of its Euler angles, agrees
  // with the Heading of the same stamp and, once ALIGNED, with the truth
  std::map<std::int64_t, Heading> by_stamp;
  for (const Heading& h : headings) by_stamp[stamp_ns(h.stamp().sec(), h.stamp().nanosec())] = h;
  std::size_t aligned = 0;
  for (const Attitude& a : attitudes) {
    const Eigen::Quaterniond q(a.q_nb_w(), a.q_nb_x(), a.q_nb_y(), a.q_nb_z());
    EXPECT_NEAR(q.norm(), 1.0, 1e-9);
    EXPECT_GE(q.w(), 0.0);
    const Eigen::Matrix3d R_euler =
        estimator::rotation_from_euler(a.roll_rad(), a.pitch_rad(), a.yaw_rad());
    EXPECT_LT((q.toRotationMatrix() - R_euler).norm(), 1e-9);
    const auto it = by_stamp.find(stamp_ns(a.stamp().sec(), a.stamp().nanosec()));
    if (it != by_stamp.end()) {
      EXPECT_DOUBLE_EQ(a.yaw_rad(), it->second.heading_rad());
    }
    if (a.state() != ::gyrocompass::ALIGNED) continue;
    ++aligned;
    EXPECT_LT(angle_between_deg(q.toRotationMatrix(), R_nb_truth()), 3.0 * sigma_deg);
    EXPECT_NEAR(a.pitch_rad() / kRadPerDeg, kPitchDeg, 0.05);
    EXPECT_NEAR(a.roll_rad() / kRadPerDeg, kRollDeg, 0.05);
    EXPECT_NEAR(a.covariance_rpy_rad2()[8], std::pow(last.heading_std_rad(), 2),
                0.2 * a.covariance_rpy_rad2()[8]);
  }
  EXPECT_GT(aligned, 0U);
}

TEST_F(FastDdsInterop, RosSubscriberReadsTheImuAndHeadingMirrorsInRosFrames) {
  // GIVEN Fast DDS readers with ROS 2's topic and type names, as rmw_fastrtps creates them for
  // a node subscribing to /auv1/imu/data (sensor_msgs/msg/Imu) and /auv1/heading (Float64)
  test::FastDdsParticipant participant(kRosMirrorDomain);
  test::FastDdsReader<sensor_msgs::msg::dds_::Imu_PubSubType> imu_reader(participant,
                                                                         "rt/auv1/imu/data");
  test::FastDdsReader<std_msgs::msg::dds_::Float64_PubSubType> heading_reader(participant,
                                                                              "rt/auv1/heading");
  test::FastDdsReader<::gyrocompass::AttitudePubSubType> attitude_reader(participant,
                                                                         "gyrocompass/Attitude");
  EXPECT_EQ(imu_reader.type_name(), "sensor_msgs::msg::dds_::Imu_");
  EXPECT_EQ(heading_reader.type_name(), "std_msgs::msg::dds_::Float64_");

  // WHEN gyrocompass runs with the ROS 2 mirror on, namespace auv1
  std::vector<Imu> imus;
  std::vector<Float64> ros_headings;
  std::vector<Attitude> attitudes;
  std::string err;
  const int code = run_component(
      kRosMirrorDomain, {"--set", "ros2.enabled=true", "--set", "ros2.namespace=auv1"},
      [&] {
        imu_reader.drain(imus, 50ms);
        heading_reader.drain(ros_headings, 0ms);
        attitude_reader.drain(attitudes, 0ms);
      },
      err);
  EXPECT_EQ(code, 0) << err;
  ASSERT_GE(imus.size(), 20U) << err;
  ASSERT_FALSE(ros_headings.empty()) << err;
  ASSERT_FALSE(attitudes.empty()) << err;

  // THEN every Imu sample is in imu_link, with a unit quaternion
  std::map<std::int64_t, Attitude> attitude_by_stamp;
  for (const Attitude& a : attitudes) {
    attitude_by_stamp[stamp_ns(a.stamp().sec(), a.stamp().nanosec())] = a;
  }
  const estimator::EarthModel earth(kLatitudeDeg, 0.0);
  const Eigen::Matrix3d R_nb = R_nb_truth();
  // Truth in FLU body coordinates: the earth rate and the specific force at rest (-gravity).
  const Eigen::Vector3d omega_flu =
      estimator::flu_from_frd(R_nb.transpose() * earth.omega_ie_n_rad_s());
  const Eigen::Vector3d f_flu = estimator::flu_from_frd(R_nb.transpose() * -earth.gravity_n_m_s2());
  Eigen::Vector3d omega_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d f_sum = Eigen::Vector3d::Zero();
  std::size_t paired = 0;
  for (const Imu& imu : imus) {
    EXPECT_EQ(imu.header().frame_id(), "imu_link");
    const Eigen::Quaterniond q(imu.orientation().w(), imu.orientation().x(), imu.orientation().y(),
                               imu.orientation().z());
    EXPECT_NEAR(q.norm(), 1.0, 1e-9);
    omega_sum += Eigen::Vector3d(imu.angular_velocity().x(), imu.angular_velocity().y(),
                                 imu.angular_velocity().z());
    f_sum += Eigen::Vector3d(imu.linear_acceleration().x(), imu.linear_acceleration().y(),
                             imu.linear_acceleration().z());
    // rates and accelerations carry no covariance (not provided: element 0 = -1)
    EXPECT_EQ(imu.angular_velocity_covariance()[0], -1.0);
    EXPECT_EQ(imu.linear_acceleration_covariance()[0], -1.0);
    // the orientation is the Attitude of the same stamp converted to ENU/FLU, its covariance
    // the converted rpy covariance
    const auto it = attitude_by_stamp.find(
        stamp_ns(imu.header().stamp().sec(), imu.header().stamp().nanosec()));
    if (it == attitude_by_stamp.end()) continue;
    ++paired;
    const Attitude& a = it->second;
    const Eigen::Quaterniond q_nb(a.q_nb_w(), a.q_nb_x(), a.q_nb_y(), a.q_nb_z());
    EXPECT_LT(
        (q.toRotationMatrix() - estimator::R_enu_flu_from_R_nb(q_nb.toRotationMatrix())).norm(),
        1e-9);
    Eigen::Matrix3d cov_frd;
    for (int k = 0; k < 9; ++k) cov_frd(k / 3, k % 3) = a.covariance_rpy_rad2()[k];
    const Eigen::Matrix3d cov_flu = estimator::rpy_covariance_enu_flu_from_ned_frd(cov_frd);
    for (int k = 0; k < 9; ++k) {
      EXPECT_NEAR(imu.orientation_covariance()[k], cov_flu(k / 3, k % 3),
                  1e-12 + 1e-9 * std::abs(cov_flu(k / 3, k % 3)));
    }
  }
  EXPECT_GT(paired, 0U);
  // and the final orientation is the truth in ENU/FLU within 3 sigma of heading
  const Imu& last = imus.back();
  const Eigen::Quaterniond q_last(last.orientation().w(), last.orientation().x(),
                                  last.orientation().y(), last.orientation().z());
  const double sigma_rad = std::sqrt(last.orientation_covariance()[8]);
  EXPECT_LT(sigma_rad / kRadPerDeg, 2.0);
  EXPECT_LT(angle_between_deg(q_last.toRotationMatrix(), estimator::R_enu_flu_from_R_nb(R_nb)),
            3.0 * sigma_rad / kRadPerDeg);
  // and the ROS up axis sees +g at rest: the averaged specific force and rate are the truth
  // (white noise of one 0.1 s average: 1.1e-5 rad/s and 3.7e-3 m/s^2; the mean of n of them is
  // checked to 5 sigma)
  const double n = static_cast<double>(imus.size());
  EXPECT_GT(f_flu.z(), 0.0);
  EXPECT_LT((f_sum / n - f_flu).norm(), 5.0 * 3.7e-3 * std::sqrt(3.0 / n))
      << (f_sum / n).transpose();
  EXPECT_LT((omega_sum / n - omega_flu).norm(), 5.0 * 1.1e-5 * std::sqrt(3.0 / n))
      << (omega_sum / n).transpose() << " vs " << omega_flu.transpose();
  // and the heading mirror ends on the true heading within 3 sigma (clockwise from north)
  EXPECT_LT(heading_error_deg(ros_headings.back().data() / kRadPerDeg, kHeadingDeg),
            3.0 * sigma_rad / kRadPerDeg);
}

}  // namespace
}  // namespace gyrocompass
