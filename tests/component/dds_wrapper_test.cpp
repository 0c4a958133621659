// DDS RAII wrappers against a real Cyclone DDS domain (loopback, private domain per test).

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "gyrocompass/component/dds/entity.hpp"
#include "gyrocompass/component/dds/error.hpp"
#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/qos.hpp"
#include "gyrocompass/component/dds/reader.hpp"
#include "gyrocompass/component/dds/topic.hpp"
#include "gyrocompass/component/dds/writer.hpp"
#include "gyrocompass/component/topic_qos.hpp"
#include "gyrocompass/component/topic_types.hpp"
#include "support/dds_test_config.hpp"

namespace gyrocompass::component {
namespace {

using namespace std::chrono_literals;

// Domain ids: tests/component/support/dds_domains.hpp (one list, distinct ids).
constexpr std::uint32_t kRoundTripDomain = gyrocompass::test::domains::kWrapperRoundTrip;
constexpr std::uint32_t kLateJoinerDomain = gyrocompass::test::domains::kWrapperLateJoiner;
constexpr std::uint32_t kEntityDomain = gyrocompass::test::domains::kWrapperEntity;
constexpr std::uint32_t kTopicErrorDomain = gyrocompass::test::domains::kWrapperTopicError;

class DdsWrapperTest : public ::testing::Test {
 protected:
  void SetUp() override { test::use_loopback_dds_config(); }
};

TEST(DdsError, CarriesCodeTextAndWhatWasBeingDone) {
  const dds::Error error(DDS_RETCODE_BAD_PARAMETER, "creating topic x");
  EXPECT_EQ(error.code(), DDS_RETCODE_BAD_PARAMETER);
  EXPECT_EQ(error.code_text(), dds_strretcode(DDS_RETCODE_BAD_PARAMETER));
  EXPECT_EQ(error.doing(), "creating topic x");
  const std::string what = error.what();
  EXPECT_NE(what.find("creating topic x"), std::string::npos) << what;
  EXPECT_NE(what.find(dds_strretcode(DDS_RETCODE_BAD_PARAMETER)), std::string::npos) << what;
  EXPECT_NE(what.find("-3"), std::string::npos) << what;
  EXPECT_TRUE((std::is_base_of_v<std::runtime_error, dds::Error>));
}

TEST(DdsError, CheckPassesResultsThroughAndThrowsOnNegative) {
  EXPECT_EQ(dds::check(0, "ok"), 0);
  EXPECT_EQ(dds::check(12345, "a handle"), 12345);
  try {
    dds::check(DDS_RETCODE_TIMEOUT, "waiting");
    FAIL() << "no throw";
  } catch (const dds::Error& e) {
    EXPECT_EQ(e.code(), DDS_RETCODE_TIMEOUT);
    EXPECT_EQ(e.doing(), "waiting");
  }
}

TEST(DdsEntity, NegativeHandleThrowsAndEmptyEntityIsFalse) {
  EXPECT_THROW(dds::Entity(DDS_RETCODE_ERROR, "creating nothing"), dds::Error);
  const dds::Entity empty;
  EXPECT_FALSE(empty);
  EXPECT_EQ(empty.get(), 0);
  EXPECT_FALSE(std::is_copy_constructible_v<dds::Entity>);
  EXPECT_TRUE(std::is_nothrow_move_constructible_v<dds::Entity>);
}

TEST_F(DdsWrapperTest, EntityMoveTransfersOwnershipAndDeletes) {
  dds::Participant participant(kEntityDomain);
  dds::Entity waitset(dds_create_waitset(participant.handle()), "creating waitset");
  const dds_entity_t handle = waitset.get();
  ASSERT_GT(handle, 0);
  dds::Entity moved(std::move(waitset));
  EXPECT_EQ(moved.get(), handle);
  EXPECT_FALSE(waitset);  // NOLINT(bugprone-use-after-move): the point of the test
  moved.reset();
  EXPECT_FALSE(moved);
  // Deleted: Cyclone no longer knows the handle.
  EXPECT_LT(dds_get_parent(handle), 0);
}

TEST(DdsParticipant, ImpossibleDomainThrowsNamingIt) {
  try {
    dds::Participant participant(233);  // port numbers out of range
    FAIL() << "no throw";
  } catch (const dds::Error& e) {
    EXPECT_NE(std::string(e.what()).find("domain 233"), std::string::npos) << e.what();
  }
}

TEST_F(DdsWrapperTest, InvalidTopicNameThrowsNamingTheTopic) {
  dds::Participant participant(kTopicErrorDomain);
  try {
    dds::Topic<gyrocompass_Heading> topic(participant, "not a valid name");
    FAIL() << "no throw";
  } catch (const dds::Error& e) {
    EXPECT_EQ(e.code(), DDS_RETCODE_BAD_PARAMETER);
    EXPECT_NE(std::string(e.what()).find("not a valid name"), std::string::npos) << e.what();
  }
}

TEST(DdsQos, CopiesAndMovesKeepThePolicies) {
  dds::Qos original;
  original.reliable(0ns).keep_last(3).transient_local(1);
  const dds::Qos copy(original);  // NOLINT(performance-unnecessary-copy-initialization)
  const dds::Qos moved(std::move(original));
  for (const dds::Qos* qos : {&copy, &moved}) {
    dds_reliability_kind_t reliability{};
    dds_duration_t blocking = -1;
    ASSERT_TRUE(dds_qget_reliability(qos->get(), &reliability, &blocking));
    EXPECT_EQ(reliability, DDS_RELIABILITY_RELIABLE);
    EXPECT_EQ(blocking, 0);
    dds_history_kind_t history{};
    int32_t depth = 0;
    ASSERT_TRUE(dds_qget_history(qos->get(), &history, &depth));
    EXPECT_EQ(history, DDS_HISTORY_KEEP_LAST);
    EXPECT_EQ(depth, 3);
    dds_durability_kind_t durability{};
    ASSERT_TRUE(dds_qget_durability(qos->get(), &durability));
    EXPECT_EQ(durability, DDS_DURABILITY_TRANSIENT_LOCAL);
  }
}

TEST(TopicQos, SliceQosAsDocumented) {
  const dds::Qos heading = latest_value_writer_qos();
  dds_reliability_kind_t reliability{};
  dds_duration_t blocking = -1;
  ASSERT_TRUE(dds_qget_reliability(heading.get(), &reliability, &blocking));
  EXPECT_EQ(reliability, DDS_RELIABILITY_RELIABLE);
  EXPECT_EQ(blocking, 0) << "the sample loop must never block on DDS";
  dds_history_kind_t history{};
  int32_t depth = 0;
  ASSERT_TRUE(dds_qget_history(heading.get(), &history, &depth));
  EXPECT_EQ(history, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(depth, 3);  // the writer keeps 3 for repairs on a lossy link; readers keep 1
  dds_durability_kind_t durability{};
  ASSERT_TRUE(dds_qget_durability(heading.get(), &durability));
  EXPECT_EQ(durability, DDS_DURABILITY_VOLATILE);

  const dds::Qos health = status_writer_qos();
  ASSERT_TRUE(dds_qget_reliability(health.get(), &reliability, &blocking));
  EXPECT_EQ(reliability, DDS_RELIABILITY_RELIABLE);
  EXPECT_EQ(blocking, 0);
  ASSERT_TRUE(dds_qget_durability(health.get(), &durability));
  EXPECT_EQ(durability, DDS_DURABILITY_TRANSIENT_LOCAL);
  ASSERT_TRUE(dds_qget_history(health.get(), &history, &depth));
  EXPECT_EQ(depth, 1);
}

TEST_F(DdsWrapperTest, HeadingRoundTripsThroughWriterAndReader) {
  dds::Participant participant(kRoundTripDomain);
  EXPECT_EQ(participant.domain_id(), kRoundTripDomain);
  dds::Topic<gyrocompass_Heading> topic(participant, kHeadingTopic);
  EXPECT_EQ(topic.name(), kHeadingTopic);
  dds::Reader<gyrocompass_Heading> reader(participant, topic, latest_value_reader_qos());
  dds::Writer<gyrocompass_Heading> writer(participant, topic, latest_value_writer_qos());

  const std::string sensor_id = test::unique_sensor_id("roundtrip");
  gyrocompass_Heading sent{};
  sent.sensor_id = const_cast<char*>(sensor_id.c_str());
  sent.stamp = {1700000000, 123456789};
  sent.state = gyrocompass_ALIGNED;
  sent.heading_rad = 2.1537;
  sent.heading_deg = 123.4;
  sent.heading_std_rad = 0.0133;
  sent.progress = 1.0;
  sent.averaging_time_s = 30.0;
  sent.window_s = 30.0;
  sent.samples = 30000;
  sent.motion_restarts = 2;
  sent.latitude_deg = 49.0;

  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (writer.matched_readers() == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_EQ(writer.matched_readers(), 1U);
  EXPECT_EQ(reader.matched_writers(), 1U);
  ASSERT_EQ(writer.write(sent, 1700000000123456789), DDS_RETCODE_OK);
  EXPECT_EQ(writer.wait_for_acks(2s), DDS_RETCODE_OK);

  std::vector<std::string> ids;
  gyrocompass_Heading got{};
  dds_time_t source_timestamp = 0;
  while (ids.empty() && std::chrono::steady_clock::now() < deadline) {
    if (!reader.wait(100ms)) continue;
    reader.take([&](const gyrocompass_Heading& sample, const dds_sample_info_t& info) {
      ids.emplace_back(sample.sensor_id);
      got = sample;
      got.sensor_id = nullptr;  // owned by the loan
      source_timestamp = info.source_timestamp;
    });
  }
  ASSERT_EQ(ids.size(), 1U);
  EXPECT_EQ(ids[0], sensor_id);
  EXPECT_EQ(source_timestamp, 1700000000123456789);
  EXPECT_EQ(got.stamp.sec, sent.stamp.sec);
  EXPECT_EQ(got.stamp.nanosec, sent.stamp.nanosec);
  EXPECT_EQ(got.state, gyrocompass_ALIGNED);
  EXPECT_DOUBLE_EQ(got.heading_rad, sent.heading_rad);
  EXPECT_DOUBLE_EQ(got.heading_deg, sent.heading_deg);
  EXPECT_DOUBLE_EQ(got.heading_std_rad, sent.heading_std_rad);
  EXPECT_DOUBLE_EQ(got.progress, 1.0);
  EXPECT_DOUBLE_EQ(got.averaging_time_s, 30.0);
  EXPECT_DOUBLE_EQ(got.window_s, 30.0);
  EXPECT_EQ(got.samples, 30000U);
  EXPECT_EQ(got.motion_restarts, 2U);
  EXPECT_DOUBLE_EQ(got.latitude_deg, 49.0);
  EXPECT_FALSE(reader.wait(50ms)) << "taken samples are gone";
}

TEST_F(DdsWrapperTest, HealthIsKeptForALateJoiningReader) {
  dds::Participant participant(kLateJoinerDomain);
  dds::Topic<gyrocompass_Health> topic(participant, kHealthTopic);
  dds::Writer<gyrocompass_Health> writer(participant, topic, status_writer_qos());
  const std::string sensor_id = test::unique_sensor_id("latejoin");
  const std::string source = "sim";
  const std::string error_text = "none";
  gyrocompass_Health health{};
  health.sensor_id = const_cast<char*>(sensor_id.c_str());
  health.source = const_cast<char*>(source.c_str());
  health.last_error = const_cast<char*>(error_text.c_str());
  for (std::uint64_t frames : {1U, 2U, 3U}) {
    health.frames_ok = frames;
    ASSERT_EQ(writer.write(health), DDS_RETCODE_OK);
  }
  // The reader is created after the writes: TRANSIENT_LOCAL keeps the latest one (KEEP_LAST 1).
  dds::Reader<gyrocompass_Health> reader(participant, topic, status_reader_qos());
  std::vector<std::uint64_t> frames_seen;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (frames_seen.empty() && std::chrono::steady_clock::now() < deadline) {
    if (!reader.wait(100ms)) continue;
    reader.take([&](const gyrocompass_Health& sample, const dds_sample_info_t&) {
      frames_seen.push_back(sample.frames_ok);
      EXPECT_STREQ(sample.source, "sim");
    });
  }
  ASSERT_EQ(frames_seen.size(), 1U);
  EXPECT_EQ(frames_seen[0], 3U);
}

}  // namespace
}  // namespace gyrocompass::component
