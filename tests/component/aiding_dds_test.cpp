// The aiding inputs of the running component through real DDS, in-process: Velocity (DVL) and
// Depth samples from a test writer are validated, counted in Health (with the reason of a
// refusal) and handed to the filter; the filter's Navigation output arrives at 10 Hz with an
// honest covariance, and its ROS 2 mirror (nav_msgs/Odometry) decodes in REP 105 frames.

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "gyrocompass/component/component.hpp"
#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/reader.hpp"
#include "gyrocompass/component/dds/topic.hpp"
#include "gyrocompass/component/dds/writer.hpp"
#include "gyrocompass/component/idl_time.hpp"
#include "gyrocompass/component/ros2_types.hpp"
#include "gyrocompass/component/topic_qos.hpp"
#include "gyrocompass/component/topic_types.hpp"
#include "gyrocompass/hal/sim/sim_source.hpp"
#include "gyrocompass/runtime/stamp_clock.hpp"
#include "support/dds_test_config.hpp"
#include "support/repeating_thread.hpp"
#include "support/running_component.hpp"

namespace gyrocompass::component {
namespace {

using namespace std::chrono_literals;
// The component on a thread, the static IMU at 49 deg N (in real time here: the stamps of a sender
// on the wall clock then land on its device time line): support/running_component.hpp.
using test::RunningComponent;
using test::static_sim;

config::Config filter_config_for(std::uint32_t domain, const std::string& sensor_id) {
  config::Config config;
  config.sensor_id = sensor_id;
  config.latitude_deg = 49.0;
  config.domain_id = domain;
  config.alignment_method = estimator::AlignmentMethod::kFilter;
  config.alignment.window_s = 10.0;
  return config;
}

gyrocompass_Time now_stamp() { return to_idl_time(runtime::wall_clock_ns()); }

struct HealthSeen {
  std::uint64_t samples_total = 0;
  std::uint64_t velocities_accepted = 0;
  std::uint64_t velocities_rejected = 0;
  std::uint64_t velocities_used = 0;
  std::uint64_t velocities_invalid = 0;
  std::uint64_t depths_accepted = 0;
  std::uint64_t depths_rejected = 0;
  std::uint64_t depths_used = 0;
  std::uint64_t positions_rejected = 0;
  std::string last_input_rejection;
};

/// A participant of the test: Health reader, Velocity and Depth writers.
struct Peer {
  explicit Peer(std::uint32_t domain)
      : participant(domain),
        health_topic(participant, kHealthTopic),
        velocity_topic(participant, kVelocityTopic),
        depth_topic(participant, kDepthTopic),
        health(participant, health_topic, status_reader_qos(100000)),
        velocity_writer(participant, velocity_topic, test::peer_writer_qos(8)),
        depth_writer(participant, depth_topic, test::peer_writer_qos(8)) {}

  bool inputs_matched(std::chrono::milliseconds timeout) const {
    return test::publications_matched({velocity_writer.handle(), depth_writer.handle()}, timeout);
  }

  void send_velocity(const std::string& target, const Eigen::Vector3d& v_m_s, double sigma_m_s,
                     bool valid = true, std::optional<gyrocompass_Time> stamp = std::nullopt) {
    gyrocompass_Velocity msg{};
    msg.sensor_id = const_cast<char*>(target.c_str());
    msg.stamp = stamp.value_or(now_stamp());
    msg.valid = valid;
    for (int i = 0; i < 3; ++i) {
      msg.velocity_dvl_m_s[i] = v_m_s[i];
      msg.sigma_m_s[i] = sigma_m_s;
    }
    msg.source = const_cast<char*>("test dvl");
    ASSERT_GE(velocity_writer.write(msg), 0);
  }

  void send_depth(const std::string& target, double depth_m, double sigma_m, bool valid = true) {
    gyrocompass_Depth msg{};
    msg.sensor_id = const_cast<char*>(target.c_str());
    msg.stamp = now_stamp();
    msg.valid = valid;
    msg.depth_m = depth_m;
    msg.sigma_m = sigma_m;
    msg.source = const_cast<char*>("test pressure");
    ASSERT_GE(depth_writer.write(msg), 0);
  }

  /// Takes Health samples of `id` until `until_ok` holds for one (or the timeout).
  bool health_until(const std::string& id, std::chrono::milliseconds timeout,
                    const std::function<bool(const HealthSeen&)>& until_ok, HealthSeen& last) {
    return test::take_until(health, timeout,
                            [&](const gyrocompass_Health& s, const dds_sample_info_t&) {
                              if (id != s.sensor_id) return false;
                              last = HealthSeen{.samples_total = s.samples_total,
                                                .velocities_accepted = s.velocities_accepted,
                                                .velocities_rejected = s.velocities_rejected,
                                                .velocities_used = s.velocities_used,
                                                .velocities_invalid = s.velocities_invalid,
                                                .depths_accepted = s.depths_accepted,
                                                .depths_rejected = s.depths_rejected,
                                                .depths_used = s.depths_used,
                                                .positions_rejected = s.positions_rejected,
                                                .last_input_rejection = s.last_input_rejection};
                              return until_ok(last);
                            });
  }

  dds::Participant participant;
  dds::Topic<gyrocompass_Health> health_topic;
  dds::Topic<gyrocompass_Velocity> velocity_topic;
  dds::Topic<gyrocompass_Depth> depth_topic;
  dds::Reader<gyrocompass_Health> health;
  dds::Writer<gyrocompass_Velocity> velocity_writer;
  dds::Writer<gyrocompass_Depth> depth_writer;
};

class AidingDds : public ::testing::Test {
 protected:
  void SetUp() override { test::use_loopback_dds_config(); }
};

TEST_F(AidingDds, GivenTheFilterThenVelocityAndDepthAreAcceptedOrRejectedWithTheReason) {
  // GIVEN a component running the filter on a static simulated IMU, Health at 10 Hz
  const std::string id = test::unique_sensor_id("aiding");
  config::Config config = filter_config_for(test::domains::kAidingInputs, id);
  config.health_rate_hz = 10.0;
  Peer peer(test::domains::kAidingInputs);
  RunningComponent running(config, static_sim(120.0));
  ASSERT_TRUE(peer.inputs_matched(20s)) << "component's Velocity/Depth readers not matched";
  HealthSeen h;
  ASSERT_TRUE(peer.health_until(
      id, 20s, [](const HealthSeen& s) { return s.samples_total > 0; }, h))
      << "no Health with IMU samples";

  // WHEN a valid ping and a valid depth arrive
  peer.send_velocity(id, Eigen::Vector3d(0.0, 0.0, 0.0), 0.01);
  peer.send_depth(id, 50.0, 0.05);
  // THEN both are accepted and handed to the filter
  ASSERT_TRUE(peer.health_until(
      id, 20s,
      [](const HealthSeen& s) { return s.velocities_accepted == 1 && s.depths_accepted == 1; }, h))
      << "accepted: velocities " << h.velocities_accepted << ", depths " << h.depths_accepted
      << "; last rejection: " << h.last_input_rejection;
  EXPECT_EQ(h.velocities_rejected, 0U);
  EXPECT_EQ(h.depths_rejected, 0U);

  // WHEN bad inputs arrive, one at a time: each is counted with its reason
  struct Bad {
    std::function<void()> send;
    bool velocity;
    std::string reason;
  };
  const Eigen::Vector3d nan_x(std::nan(""), 0.0, 0.0);
  const std::vector<Bad> bad = {
      {[&] { peer.send_velocity(id, nan_x, 0.01); }, true,
       "Velocity rejected: velocity_dvl_m_s[0] = nan: not a finite number, allowed [-20, 20] m/s"},
      {[&] { peer.send_velocity(id, Eigen::Vector3d(16.0, 0.0, 12.5), 0.01); }, true,
       "Velocity rejected: |velocity_dvl_m_s| = 20.303940504246953: out of range, allowed [0, "
       "20] m/s"},
      {[&] { peer.send_velocity(id, Eigen::Vector3d(0.1, 0.0, 0.0), 0.0); }, true,
       "Velocity rejected: sigma_m_s[0] = 0: out of range, allowed (0, 5] m/s"},
      {[&] {
         peer.send_velocity(id, Eigen::Vector3d(0.1, 0.0, 0.0), 0.01, true,
                            gyrocompass_Time{.sec = 0, .nanosec = 0});
       },
       true,
       "Velocity rejected: stamp = 0: not set, the time of the measurement is needed (UTC, the "
       "IMU's clock)"},
      {[&] { peer.send_depth(id, 13000.0, 0.05); }, false,
       "Depth rejected: depth_m = 13000: out of range, allowed [-100, 12000] m"},
      {[&] { peer.send_depth(id, 10.0, -1.0); }, false,
       "Depth rejected: sigma_m = -1: out of range, allowed (0, 100] m"},
  };
  std::uint64_t velocities_rejected = 0;
  std::uint64_t depths_rejected = 0;
  for (const Bad& b : bad) {
    b.send();
    (b.velocity ? velocities_rejected : depths_rejected) += 1;
    ASSERT_TRUE(peer.health_until(
        id, 20s,
        [&](const HealthSeen& s) {
          return s.velocities_rejected == velocities_rejected &&
                 s.depths_rejected == depths_rejected;
        },
        h))
        << "expected: " << b.reason << "; counts " << h.velocities_rejected << "/"
        << h.depths_rejected << ", last: " << h.last_input_rejection;
    EXPECT_EQ(h.last_input_rejection, b.reason);
  }

  // WHEN a ping of exactly 20 m/s arrives THEN it is accepted (the limit is allowed)
  peer.send_velocity(id, Eigen::Vector3d(12.0, 16.0, 0.0), 0.01);
  ASSERT_TRUE(peer.health_until(
      id, 20s, [](const HealthSeen& s) { return s.velocities_accepted == 2; }, h))
      << "|v| = 20 m/s not accepted; last rejection: " << h.last_input_rejection;

  // WHEN a ping without bottom lock (values NaN) and inputs for another gyrocompass arrive
  peer.send_velocity(id, nan_x, std::nan(""), /*valid=*/false);
  peer.send_velocity("someone-else", nan_x, 0.01);
  peer.send_depth("someone-else", 1e6, 0.1);
  // THEN the no-lock ping is handed over and the filter counts it invalid; the others are not
  // ours to count
  ASSERT_TRUE(peer.health_until(
      id, 20s,
      [](const HealthSeen& s) { return s.velocities_accepted == 3 && s.velocities_invalid == 1; },
      h))
      << "accepted " << h.velocities_accepted << ", invalid " << h.velocities_invalid;
  EXPECT_EQ(h.velocities_rejected, 4U);
  EXPECT_EQ(h.depths_rejected, 2U);
  EXPECT_EQ(h.depths_accepted, 1U);
  EXPECT_EQ(h.positions_rejected, 0U);
  running.join();
  EXPECT_EQ(running.summary().publish_errors, 0U);
}

TEST_F(AidingDds, GivenTriadThenVelocityAndDepthAreRejectedNamingTheMethod) {
  const std::string id = test::unique_sensor_id("aiding-triad");
  config::Config config = filter_config_for(test::domains::kAidingTriad, id);
  config.alignment_method = estimator::AlignmentMethod::kTriad;
  config.health_rate_hz = 10.0;
  Peer peer(test::domains::kAidingTriad);
  RunningComponent running(config, static_sim(60.0));
  ASSERT_TRUE(peer.inputs_matched(20s));
  HealthSeen h;
  ASSERT_TRUE(peer.health_until(
      id, 20s, [](const HealthSeen& s) { return s.samples_total > 0; }, h));
  peer.send_velocity(id, Eigen::Vector3d(0.5, 0.0, 0.0), 0.01);
  ASSERT_TRUE(peer.health_until(
      id, 20s, [](const HealthSeen& s) { return s.velocities_rejected == 1; }, h));
  EXPECT_EQ(h.last_input_rejection,
            "Velocity rejected: needs alignment.method filter (the method in use is triad)");
  peer.send_depth(id, 20.0, 0.1);
  ASSERT_TRUE(peer.health_until(
      id, 20s, [](const HealthSeen& s) { return s.depths_rejected == 1; }, h));
  EXPECT_EQ(h.last_input_rejection,
            "Depth rejected: needs alignment.method filter (the method in use is triad)");
  EXPECT_EQ(h.velocities_accepted, 0U);
  EXPECT_EQ(h.depths_accepted, 0U);
}

struct NavigationSeen {
  std::int64_t stamp_ns = 0;
  gyrocompass_AlignmentState state = gyrocompass_WAITING;
  bool velocity_aided = false;
  bool depth_aided = false;
  Eigen::Vector3d velocity_ned_m_s = Eigen::Vector3d::Zero();
  Eigen::Matrix3d velocity_cov = Eigen::Matrix3d::Zero();
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d position_cov = Eigen::Matrix3d::Zero();
};

Eigen::Matrix3d matrix_of(const double (&v)[9]) {
  Eigen::Matrix3d m;
  for (int k = 0; k < 9; ++k) m(k / 3, k % 3) = v[k];
  return m;
}

::testing::AssertionResult is_covariance(const Eigen::Matrix3d& p) {
  if ((p - p.transpose()).cwiseAbs().maxCoeff() > 1e-12 * p.diagonal().maxCoeff()) {
    return ::testing::AssertionFailure() << "not symmetric:\n" << p;
  }
  if (!(p.diagonal().minCoeff() > 0.0) || p.llt().info() != Eigen::Success) {
    return ::testing::AssertionFailure() << "not positive definite:\n" << p;
  }
  return ::testing::AssertionSuccess();
}

TEST_F(AidingDds, GivenDvlAndDepthAidingThenNavigationArrivesAt10HzAndTheOdometryMirrorDecodes) {
  // GIVEN the filter on a static IMU with the ROS 2 mirror on, and a DVL seeing zero velocity
  // and a depth sensor at 50 m, both at 5 Hz, stamped on the wall clock
  const std::string id = test::unique_sensor_id("aiding-nav");
  const std::string ros_namespace = "aiding_nav_" + std::to_string(::getpid());
  config::Config config = filter_config_for(test::domains::kAidingNavigation, id);
  config.ros2.enabled = true;
  config.ros2.ros_namespace = ros_namespace;
  Peer peer(test::domains::kAidingNavigation);
  dds::Topic<gyrocompass_Navigation> navigation_topic(peer.participant, kNavigationTopic);
  dds::Reader<gyrocompass_Navigation> navigation(peer.participant, navigation_topic,
                                                 latest_value_reader_qos(100000));
  dds::Topic<nav_msgs_msg_dds__Odometry_> odometry_topic(peer.participant,
                                                         ros2_odometry_topic(ros_namespace));
  dds::Qos odometry_qos;
  odometry_qos.reliable(100ms).keep_last(100000).volatile_durability();
  dds::Reader<nav_msgs_msg_dds__Odometry_> odometry(peer.participant, odometry_topic, odometry_qos);
  RunningComponent running(config, static_sim(180.0));
  ASSERT_TRUE(peer.inputs_matched(20s));
  // Pings before the first IMU sample are refused (no device time to map their stamps to): wait
  // for the component's first samples, which a loaded machine may take seconds to deliver.
  HealthSeen started;
  ASSERT_TRUE(peer.health_until(
      id, 60s, [](const HealthSeen& s) { return s.samples_total > 0; }, started));
  test::RepeatingThread pinger(200ms, [&] {
    peer.send_velocity(id, Eigen::Vector3d::Zero(), 0.01);
    peer.send_depth(id, 50.0, 0.05);
  });

  // WHEN the filter runs aided: collect 30 consecutive aided Navigation samples
  std::vector<NavigationSeen> seen;
  const auto until = std::chrono::steady_clock::now() + 120s;
  while (seen.size() < 30 && std::chrono::steady_clock::now() < until) {
    if (!navigation.wait(200ms)) continue;
    navigation.take([&](const gyrocompass_Navigation& s, const dds_sample_info_t& info) {
      if (id != s.sensor_id || !info.valid_data) return;
      if (!s.velocity_aided || !s.depth_aided) {
        seen.clear();  // consecutive aided samples only
        return;
      }
      seen.push_back(NavigationSeen{
          .stamp_ns = from_idl_time(s.stamp),
          .state = s.state,
          .velocity_aided = s.velocity_aided,
          .depth_aided = s.depth_aided,
          .velocity_ned_m_s = {s.velocity_ned_m_s[0], s.velocity_ned_m_s[1], s.velocity_ned_m_s[2]},
          .velocity_cov = matrix_of(s.velocity_covariance_m2_s2),
          .position_ned_m = {s.position_ned_m[0], s.position_ned_m[1], s.position_ned_m[2]},
          .position_cov = matrix_of(s.position_covariance_m2)});
    });
  }
  ASSERT_GE(seen.size(), 30U) << "no 30 consecutive DVL- and depth-aided Navigation samples";

  // THEN they come at 10 Hz of device time (stamps 100 ms apart)
  for (std::size_t i = 1; i < seen.size(); ++i) {
    EXPECT_NEAR(static_cast<double>(seen[i].stamp_ns - seen[i - 1].stamp_ns) * 1e-9, 0.1, 0.002)
        << "sample " << i;
  }
  // AND every one has a valid covariance, and the velocity of the still IMU is zero within
  // 3 sigma, the sigma small as a 1 cm/s DVL makes it
  for (const NavigationSeen& n : seen) {
    EXPECT_NE(n.state, gyrocompass_WAITING);
    EXPECT_NE(n.state, gyrocompass_FAULT);
    ASSERT_TRUE(is_covariance(n.velocity_cov));
    ASSERT_TRUE(is_covariance(n.position_cov));
    for (int i = 0; i < 3; ++i) {
      const double sigma = std::sqrt(n.velocity_cov(i, i));
      EXPECT_LT(sigma, 0.05) << "velocity axis " << i;
      EXPECT_LE(std::abs(n.velocity_ned_m_s[i]), 3.0 * sigma) << "velocity axis " << i;
    }
    // the depth sensor holds the down position: within 3 sigma of where it started
    EXPECT_LE(std::abs(n.position_ned_m.z()), 3.0 * std::sqrt(n.position_cov(2, 2)));
  }

  // AND the Odometry mirror of one of them decodes in REP 105 frames
  const NavigationSeen* match = nullptr;
  const auto odom_until = std::chrono::steady_clock::now() + 20s;
  while (match == nullptr && std::chrono::steady_clock::now() < odom_until) {
    if (!odometry.wait(200ms)) continue;
    odometry.take([&](const nav_msgs_msg_dds__Odometry_& s, const dds_sample_info_t& info) {
      if (match != nullptr || !info.valid_data) return;
      const std::int64_t stamp_ns =
          static_cast<std::int64_t>(s.header.stamp.sec) * 1'000'000'000 + s.header.stamp.nanosec;
      for (const NavigationSeen& n : seen) {
        if (n.stamp_ns != stamp_ns) continue;
        match = &n;
        EXPECT_STREQ(s.header.frame_id, "odom");
        EXPECT_STREQ(s.child_frame_id, "imu_link");
        // position in ENU: east, north, up
        EXPECT_EQ(s.pose.pose.position.x, n.position_ned_m.y());
        EXPECT_EQ(s.pose.pose.position.y, n.position_ned_m.x());
        EXPECT_EQ(s.pose.pose.position.z, -n.position_ned_m.z());
        EXPECT_DOUBLE_EQ(s.pose.covariance[0], n.position_cov(1, 1));
        EXPECT_DOUBLE_EQ(s.pose.covariance[7], n.position_cov(0, 0));
        EXPECT_DOUBLE_EQ(s.pose.covariance[14], n.position_cov(2, 2));
        // the orientation: a unit quaternion; heading 30 deg is ROS yaw 60 deg
        const Eigen::Quaterniond q(s.pose.pose.orientation.w, s.pose.pose.orientation.x,
                                   s.pose.pose.orientation.y, s.pose.pose.orientation.z);
        EXPECT_NEAR(q.norm(), 1.0, 1e-9);
        const Eigen::Vector3d x_enu = q.toRotationMatrix() * Eigen::Vector3d::UnitX();
        EXPECT_NEAR(std::atan2(x_enu.y(), x_enu.x()) * 180.0 / std::numbers::pi, 60.0, 5.0);
        // the twist covariance: the velocity's variances (rotated, same trace), and the rate's
        const double trace = s.twist.covariance[0] + s.twist.covariance[7] + s.twist.covariance[14];
        EXPECT_NEAR(trace, n.velocity_cov.trace(), 1e-9 * n.velocity_cov.trace());
        EXPECT_GT(s.twist.covariance[21], 0.0);
        EXPECT_GT(s.twist.covariance[35], 0.0);
      }
    });
  }
  EXPECT_NE(match, nullptr) << "no Odometry with the stamp of a Navigation sample";

  // AND Health says the filter used the pings and readings
  HealthSeen h;
  EXPECT_TRUE(peer.health_until(
      id, 10s, [](const HealthSeen& s) { return s.velocities_used > 0 && s.depths_used > 0; }, h))
      << "used: velocities " << h.velocities_used << ", depths " << h.depths_used;
  EXPECT_EQ(h.velocities_rejected, 0U) << h.last_input_rejection;
  EXPECT_EQ(h.depths_rejected, 0U) << h.last_input_rejection;
}

}  // namespace
}  // namespace gyrocompass::component
