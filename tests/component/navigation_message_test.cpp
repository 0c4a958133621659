// The Navigation sample from the filter's navigation output, and its ROS 2 mirror
// nav_msgs/Odometry (REP 105 frames, ENU/FLU): conversions on known values, no DDS.

#include "gyrocompass/component/navigation_message.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <string>

#include "gyrocompass/component/ros2_odometry_message.hpp"

namespace gyrocompass::component {
namespace {

constexpr double kPi = std::numbers::pi;

estimator::NavigationSolution sample_navigation() {
  estimator::NavigationSolution n;
  n.t_ns = 12'300'000'000;
  n.valid = true;
  n.velocity_aided = true;
  n.depth_aided = false;
  n.velocity_n_m_s = Eigen::Vector3d(0.0, 2.0, 0.0);  // east
  n.velocity_cov_m2_s2 << 0.01, 0.0, 0.0, 0.0, 0.04, 0.0, 0.0, 0.0, 0.09;
  n.position_n_m = Eigen::Vector3d(10.0, 20.0, 5.0);
  n.position_cov_m2 << 1.0, 0.5, 0.0, 0.5, 4.0, 0.0, 0.0, 0.0, 9.0;
  n.distance_m = 22.5;
  return n;
}

TEST(NavigationMessage, GivenTheFilterOutputThenEveryFieldIsCopiedRowMajor) {
  estimator::NavigationSolution n = sample_navigation();
  n.velocity_cov_m2_s2(0, 1) = 0.002;  // not symmetric: shows the order
  n.position_cov_m2(2, 0) = 0.7;
  const std::string id = "auv1";
  const gyrocompass_Navigation msg = make_navigation(n, estimator::AlignmentState::kNavigating, id,
                                                     {.sec = 1766040012, .nanosec = 300000000});
  EXPECT_STREQ(msg.sensor_id, "auv1");
  EXPECT_EQ(msg.stamp.sec, 1766040012);
  EXPECT_EQ(msg.stamp.nanosec, 300000000U);
  EXPECT_EQ(msg.state, gyrocompass_NAVIGATING);
  EXPECT_TRUE(msg.velocity_aided);
  EXPECT_FALSE(msg.depth_aided);
  EXPECT_EQ(msg.velocity_ned_m_s[1], 2.0);
  EXPECT_EQ(msg.position_ned_m[0], 10.0);
  EXPECT_EQ(msg.position_ned_m[1], 20.0);
  EXPECT_EQ(msg.position_ned_m[2], 5.0);
  EXPECT_EQ(msg.velocity_covariance_m2_s2[0], 0.01);
  EXPECT_EQ(msg.velocity_covariance_m2_s2[1], 0.002);  // (0, 1)
  EXPECT_EQ(msg.velocity_covariance_m2_s2[3], 0.0);    // (1, 0)
  EXPECT_EQ(msg.velocity_covariance_m2_s2[8], 0.09);
  EXPECT_EQ(msg.position_covariance_m2[1], 0.5);
  EXPECT_EQ(msg.position_covariance_m2[6], 0.7);  // (2, 0)
  EXPECT_EQ(msg.position_covariance_m2[2], 0.0);  // (0, 2)
  EXPECT_EQ(msg.position_covariance_m2[4], 4.0);
  EXPECT_EQ(msg.distance_m, 22.5);
}

gyrocompass_Attitude heading_east_level() {
  gyrocompass_Attitude a{};
  a.stamp = {.sec = 1766040012, .nanosec = 300000000};
  const Eigen::Quaterniond q(Eigen::AngleAxisd(kPi / 2.0, Eigen::Vector3d::UnitZ()));
  a.q_nb_w = q.w();
  a.q_nb_x = q.x();
  a.q_nb_y = q.y();
  a.q_nb_z = q.z();
  const double cov[9] = {1e-6, 2e-7, 3e-7, 2e-7, 2e-6, 4e-7, 3e-7, 4e-7, 1e-4};
  for (int k = 0; k < 9; ++k) a.covariance_rpy_rad2[k] = cov[k];
  return a;
}

TEST(Ros2Odometry, GivenALevelImuHeadingEastMovingForwardThenPoseAndTwistAreInOdomAndImuLink) {
  // GIVEN a level IMU heading east (090), moving east at 2 m/s, 10 m north, 20 m east and 5 m
  // below where the filter started, turning right at 0.1 rad/s
  const std::string id = "auv1";
  const gyrocompass_Navigation nav =
      make_navigation(sample_navigation(), estimator::AlignmentState::kNavigating, id,
                      {.sec = 1766040012, .nanosec = 300000000});
  const double rate_variance = 2.5e-9;
  // WHEN converted
  const nav_msgs_msg_dds__Odometry_ odom =
      make_ros2_odometry(nav, heading_east_level(), Eigen::Vector3d(0.0, 0.0, 0.1), rate_variance);
  // THEN the frames are REP 105's, the stamp the Navigation's
  EXPECT_STREQ(odom.header.frame_id, "odom");
  EXPECT_STREQ(odom.child_frame_id, "imu_link");
  EXPECT_EQ(odom.header.stamp.sec, 1766040012);
  EXPECT_EQ(odom.header.stamp.nanosec, 300000000U);
  // AND the position is ENU: 20 m east, 10 m north, 5 m down
  EXPECT_EQ(odom.pose.pose.position.x, 20.0);
  EXPECT_EQ(odom.pose.pose.position.y, 10.0);
  EXPECT_EQ(odom.pose.pose.position.z, -5.0);
  // AND heading east is ROS yaw 0: the identity
  EXPECT_NEAR(odom.pose.pose.orientation.w, 1.0, 1e-12);
  EXPECT_NEAR(odom.pose.pose.orientation.x, 0.0, 1e-12);
  EXPECT_NEAR(odom.pose.pose.orientation.y, 0.0, 1e-12);
  EXPECT_NEAR(odom.pose.pose.orientation.z, 0.0, 1e-12);
  // AND the position covariance is in ENU: var(E) 4, var(N) 1, cov(E, N) 0.5, var(U) 9
  const double* P = odom.pose.covariance;
  EXPECT_DOUBLE_EQ(P[0], 4.0);
  EXPECT_DOUBLE_EQ(P[1], 0.5);
  EXPECT_DOUBLE_EQ(P[6], 0.5);
  EXPECT_DOUBLE_EQ(P[7], 1.0);
  EXPECT_DOUBLE_EQ(P[14], 9.0);
  // the orientation block is the Attitude's in ROS angles: variances kept, cov(roll, pitch) and
  // cov(roll, yaw) negated, cov(pitch, yaw) kept
  EXPECT_DOUBLE_EQ(P[21], 1e-6);
  EXPECT_DOUBLE_EQ(P[28], 2e-6);
  EXPECT_DOUBLE_EQ(P[35], 1e-4);
  EXPECT_DOUBLE_EQ(P[22], -2e-7);
  EXPECT_DOUBLE_EQ(P[23], -3e-7);
  EXPECT_DOUBLE_EQ(P[29], 4e-7);
  // no position-orientation cross terms
  EXPECT_EQ(P[3], 0.0);
  EXPECT_EQ(P[18], 0.0);
  // AND the twist is in imu_link (FLU): 2 m/s forward; turning right is a negative rate about up
  EXPECT_NEAR(odom.twist.twist.linear.x, 2.0, 1e-12);
  EXPECT_NEAR(odom.twist.twist.linear.y, 0.0, 1e-12);
  EXPECT_NEAR(odom.twist.twist.linear.z, 0.0, 1e-12);
  EXPECT_EQ(odom.twist.twist.angular.x, 0.0);
  EXPECT_EQ(odom.twist.twist.angular.z, -0.1);
  // its covariance: body x is east (0.04), body y (left) is north (0.01), up 0.09
  const double* T = odom.twist.covariance;
  EXPECT_NEAR(T[0], 0.04, 1e-15);
  EXPECT_NEAR(T[7], 0.01, 1e-15);
  EXPECT_NEAR(T[14], 0.09, 1e-15);
  EXPECT_NEAR(T[1], 0.0, 1e-15);
  EXPECT_EQ(T[21], rate_variance);
  EXPECT_EQ(T[28], rate_variance);
  EXPECT_EQ(T[35], rate_variance);
  EXPECT_EQ(T[22], 0.0);
}

}  // namespace
}  // namespace gyrocompass::component
