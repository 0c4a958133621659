// QoS per topic kind (docs/qos.md) seen from a reader: what a refused reader does to the writer's
// counters, that a missed deadline is counted when publishing stops, that lifespan keeps stale
// Heading out of a reader that takes late, and the Health fields the counters end up in.
// In-process DDS on the loopback configuration; domains from support/dds_domains.hpp.

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <string>
#include <thread>

#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/reader.hpp"
#include "gyrocompass/component/dds/topic.hpp"
#include "gyrocompass/component/health_message.hpp"
#include "gyrocompass/component/idl_time.hpp"
#include "gyrocompass/component/publisher.hpp"
#include "gyrocompass/component/topic_qos.hpp"
#include "gyrocompass/component/topic_types.hpp"
#include "gyrocompass/runtime/stamp_clock.hpp"
#include "support/dds_test_config.hpp"

namespace gyrocompass {
namespace {

using namespace std::chrono_literals;
using component::Ownership;
using component::Publisher;
using component::PublisherSettings;
using component::dds::Participant;
using component::dds::Qos;
using component::dds::Reader;
using component::dds::Topic;

constexpr std::uint32_t kIncompatibleDomain = gyrocompass::test::domains::kQosIncompatible;
constexpr std::uint32_t kDeadlineDomain = gyrocompass::test::domains::kQosDeadline;
constexpr std::uint32_t kLifespanDomain = gyrocompass::test::domains::kQosLifespan;

/// Polls `done` every 20 ms until it holds or `limit` passed; returns its last value.
bool eventually(const std::function<bool()>& done, std::chrono::milliseconds limit = 5s) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(20ms);
  }
  return true;
}

gyrocompass_Heading heading_sample(const std::string& sensor_id, double heading_deg) {
  gyrocompass_Heading msg{};
  msg.sensor_id = const_cast<char*>(sensor_id.c_str());
  msg.stamp = component::to_idl_time(runtime::wall_clock_ns());
  msg.state = gyrocompass_ALIGNED;
  msg.heading_deg = heading_deg;
  return msg;
}

class QosTest : public ::testing::Test {
 protected:
  void SetUp() override { test::use_loopback_dds_config(); }
};

TEST_F(QosTest, NavigationTimingFollowsThePublishRate) {
  // GIVEN the default 10 Hz and a slow 0.5 Hz publisher
  const component::NavigationTiming fast = component::navigation_timing(10.0);
  const component::NavigationTiming slow = component::navigation_timing(0.5);
  // THEN deadline = 3 periods, lifespan = 5 periods, lease = 10 periods but at least 1 s
  EXPECT_EQ(fast.deadline, 300ms);
  EXPECT_EQ(fast.lifespan, 500ms);
  EXPECT_EQ(fast.lease, 1s);
  EXPECT_EQ(slow.deadline, 6s);
  EXPECT_EQ(slow.lifespan, 10s);
  EXPECT_EQ(slow.lease, 20s);
}

TEST_F(QosTest, AttitudeTimingFollowsItsOwnRateAndTheLeaseFollowsHeading) {
  // GIVEN the tether rates: Heading 10 Hz, Attitude 1 Hz
  const component::NavigationQosSettings tether{.publish_rate_hz = 10.0, .attitude_rate_hz = 1.0};
  const auto heading = component::navigation_timing(tether, component::NavigationTopic::kHeading);
  const auto attitude = component::navigation_timing(tether, component::NavigationTopic::kAttitude);
  // THEN Heading keeps its 10 Hz timing, Attitude offers 3 of its own 1 s periods as deadline
  // and 5 as lifespan, and both share Heading's lease
  EXPECT_EQ(heading.deadline, 300ms);
  EXPECT_EQ(heading.lifespan, 500ms);
  EXPECT_EQ(attitude.deadline, 3s);
  EXPECT_EQ(attitude.lifespan, 5s);
  EXPECT_EQ(attitude.lease, heading.lease);
  // AND with Attitude on every Heading (rate 0) both have the same timing
  const component::NavigationQosSettings same{.publish_rate_hz = 20.0, .attitude_rate_hz = 0.0};
  const auto with_heading =
      component::navigation_timing(same, component::NavigationTopic::kAttitude);
  EXPECT_EQ(with_heading.deadline, 150ms);
  EXPECT_EQ(with_heading.lifespan, 250ms);
}

TEST_F(QosTest, AttitudeAtItsConfiguredRateMissesNoDeadline) {
  // GIVEN the tether rates (Heading 10 Hz, Attitude 1 Hz); a 300 ms deadline on Attitude would
  // be missed about 3 times per second
  Publisher publisher(
      PublisherSettings{.domain_id = kDeadlineDomain,
                        .navigation = {.publish_rate_hz = 10.0, .attitude_rate_hz = 1.0}});
  const std::string id = test::unique_sensor_id("attitude-rate");
  gyrocompass_Attitude msg{};
  msg.sensor_id = const_cast<char*>(id.c_str());
  // WHEN Attitude is written at 1 Hz for 2.5 s
  for (int i = 0; i < 3; ++i) {
    msg.stamp = component::to_idl_time(runtime::wall_clock_ns());
    ASSERT_TRUE(publisher.publish(msg));
    std::this_thread::sleep_for(i < 2 ? 1s : 500ms);
  }
  // THEN no offered deadline was missed
  EXPECT_EQ(publisher.status().attitude.deadlines_missed, 0U);
}

TEST_F(QosTest, ReadersWithIncompatibleRequestsAreCountedAndCompatibleOnesMatched) {
  // GIVEN the component's writers (10 Hz: Heading offers a 300 ms deadline, SHARED ownership)
  Publisher publisher(PublisherSettings{.domain_id = kIncompatibleDomain});
  Participant participant(kIncompatibleDomain);
  Topic<gyrocompass_Heading> topic(participant, component::kHeadingTopic);
  // WHEN a reader with the documented QoS joins
  Reader<gyrocompass_Heading> good(participant, topic, component::latest_value_reader_qos());
  ASSERT_TRUE(eventually([&] { return publisher.status().heading.matched_readers == 1; }));
  EXPECT_EQ(publisher.status().heading.incompatible_qos, 0U);

  // AND a reader requesting a 50 ms deadline (offered 300 ms > requested: refused)
  Qos strict = component::latest_value_reader_qos();
  strict.deadline(50ms);
  Reader<gyrocompass_Heading> too_strict(participant, topic, strict);
  ASSERT_TRUE(eventually([&] { return publisher.status().heading.incompatible_qos == 1; }));
  EXPECT_EQ(publisher.status().heading.last_incompatible_policy,
            static_cast<std::uint32_t>(DDS_DEADLINE_QOS_POLICY_ID));

  // AND a reader asking for EXCLUSIVE ownership of a SHARED writer (kinds must be equal)
  Reader<gyrocompass_Heading> exclusive(
      participant, topic, component::latest_value_reader_qos(16, Ownership::kExclusive));
  ASSERT_TRUE(eventually([&] { return publisher.status().heading.incompatible_qos == 2; }));
  EXPECT_EQ(publisher.status().heading.last_incompatible_policy,
            static_cast<std::uint32_t>(DDS_OWNERSHIP_QOS_POLICY_ID));

  // THEN only the good reader is matched, and the refused readers never see data
  EXPECT_EQ(publisher.status().heading.matched_readers, 1U);
  const std::string id = test::unique_sensor_id("incompatible");
  ASSERT_TRUE(publisher.publish(heading_sample(id, 12.5)));
  ASSERT_TRUE(good.wait(2s));
  int good_samples = 0;
  good.take([&](const gyrocompass_Heading& h, const dds_sample_info_t&) {
    EXPECT_DOUBLE_EQ(h.heading_deg, 12.5);
    ++good_samples;
  });
  EXPECT_EQ(good_samples, 1);
  EXPECT_FALSE(too_strict.wait(200ms));
  EXPECT_FALSE(exclusive.wait(10ms));
  // AND the totals add up over writers (Attitude and Health have no such reader)
  EXPECT_EQ(publisher.status().total().incompatible_qos, 2U);
}

TEST_F(QosTest, DeadlineMissedIsCountedWhenPublishingStops) {
  // GIVEN Heading at 20 Hz: offered deadline 150 ms
  Publisher publisher(
      PublisherSettings{.domain_id = kDeadlineDomain, .navigation = {.publish_rate_hz = 20.0}});
  const std::string id = test::unique_sensor_id("deadline");
  // Before the first write there is no instance, so no deadline can be missed.
  std::this_thread::sleep_for(400ms);
  EXPECT_EQ(publisher.status().heading.deadlines_missed, 0U);
  // WHEN one sample is written and then publishing stops
  ASSERT_TRUE(publisher.publish(heading_sample(id, 1.0)));
  // THEN the writer counts missed deadlines, one per deadline period without a write
  ASSERT_TRUE(eventually([&] { return publisher.status().heading.deadlines_missed >= 3; }));
  // AND Attitude, never written, misses none
  EXPECT_EQ(publisher.status().attitude.deadlines_missed, 0U);
}

TEST_F(QosTest, LifespanKeepsStaleHeadingFromAReaderThatTakesLate) {
  // GIVEN a Heading writer at 10 Hz (lifespan 500 ms) and a reader that buffers 16 samples
  Publisher publisher(PublisherSettings{.domain_id = kLifespanDomain});
  Participant participant(kLifespanDomain);
  Topic<gyrocompass_Heading> topic(participant, component::kHeadingTopic);
  Reader<gyrocompass_Heading> reader(participant, topic, component::latest_value_reader_qos(16));
  ASSERT_TRUE(eventually([&] { return publisher.status().heading.matched_readers == 1; }));
  const std::string id = test::unique_sensor_id("lifespan");
  auto count_mine = [&] {
    int n = 0;
    reader.take([&](const gyrocompass_Heading& h, const dds_sample_info_t&) {
      if (id == h.sensor_id) ++n;
    });
    return n;
  };

  // WHEN a sample is taken at once, it is there (control)
  ASSERT_TRUE(publisher.publish(heading_sample(id, 2.0)));
  ASSERT_TRUE(reader.wait(2s));
  EXPECT_EQ(count_mine(), 1);

  // WHEN a sample waits in the reader longer than the lifespan
  ASSERT_TRUE(publisher.publish(heading_sample(id, 3.0)));
  std::this_thread::sleep_for(1200ms);
  // THEN it expired: the late take gets nothing stale
  EXPECT_EQ(count_mine(), 0);

  // AND a reader that joins late gets nothing from before it joined (VOLATILE)
  Reader<gyrocompass_Heading> late(participant, topic, component::latest_value_reader_qos(16));
  EXPECT_FALSE(late.wait(300ms));
}

TEST(HealthDdsStatus, ListenerCountsGoIntoHealth) {
  const std::string id = "imu-1";
  const std::string description = "sim";
  const std::string last_error;
  const std::string bit;
  const hal::SourceHealth source;
  const estimator::AlignmentSolution solution;
  component::PublisherStatus status;
  status.heading = {.matched_readers = 2,
                    .reader_matches = 3,
                    .incompatible_qos = 1,
                    .last_incompatible_policy = DDS_DEADLINE_QOS_POLICY_ID,
                    .deadlines_missed = 7,
                    .liveliness_lost = 0};
  status.attitude = {.matched_readers = 1,
                     .reader_matches = 1,
                     .incompatible_qos = 1,
                     .last_incompatible_policy = DDS_OWNERSHIP_QOS_POLICY_ID,
                     .deadlines_missed = 5,
                     .liveliness_lost = 1};
  status.health = {.matched_readers = 4, .reader_matches = 6};
  const component::HealthInputs inputs{.sensor_id = id,
                                       .source_description = description,
                                       .source = source,
                                       .solution = solution,
                                       .last_error = last_error,
                                       .bit_summary = bit,
                                       .dds_status = status};
  const gyrocompass_Health msg = component::make_health(inputs);
  EXPECT_EQ(msg.heading_readers, 2U);
  EXPECT_EQ(msg.attitude_readers, 1U);
  EXPECT_EQ(msg.health_readers, 4U);
  EXPECT_EQ(msg.reader_matches, 10U);
  EXPECT_EQ(msg.incompatible_qos_readers, 2U);
  EXPECT_EQ(msg.last_incompatible_policy, static_cast<std::uint32_t>(DDS_OWNERSHIP_QOS_POLICY_ID));
  EXPECT_EQ(msg.deadlines_missed, 12U);
  EXPECT_EQ(msg.liveliness_lost, 1U);
}

}  // namespace
}  // namespace gyrocompass
