// The Component sample loop against a scripted ImuSource and a real DDS reader in-process.

#include "gyrocompass/component/component.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <numbers>
#include <thread>
#include <vector>

#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/reader.hpp"
#include "gyrocompass/component/dds/topic.hpp"
#include "gyrocompass/component/idl_time.hpp"
#include "gyrocompass/component/topic_qos.hpp"
#include "gyrocompass/component/topic_types.hpp"
#include "gyrocompass/estimator/alignment/triad.hpp"
#include "gyrocompass/estimator/earth_model.hpp"
#include "support/dds_test_config.hpp"

namespace gyrocompass::component {
namespace {

using namespace std::chrono_literals;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr std::int64_t kPeriodNs = 1'000'000;  // 1 kHz

// Domain ids: tests/component/support/dds_domains.hpp (one list, distinct ids).
constexpr std::uint32_t kPacingDomain = gyrocompass::test::domains::kComponentPacing;
constexpr std::uint32_t kHealthDomain = gyrocompass::test::domains::kComponentHealth;
constexpr std::uint32_t kStallDomain = gyrocompass::test::domains::kComponentStall;
constexpr std::uint32_t kStopDomain = gyrocompass::test::domains::kComponentStop;
constexpr std::uint32_t kDeterminismDomain = gyrocompass::test::domains::kComponentDeterminism;

/// A noise-free static IMU: `samples` samples at 1 kHz, optionally a wall-clock stall after
/// `stall_after` samples, then the end of the stream (or never, with endless).
class ScriptedSource : public hal::ImuSource {
 public:
  struct Script {
    double heading_deg = 123.4;
    double pitch_deg = 5.0;
    double roll_deg = -3.0;
    double latitude_deg = 49.0;
    std::uint64_t samples = 5000;
    std::uint64_t stall_after = 0;  // 0: no stall
    std::chrono::milliseconds stall{0};
    bool endless_timeouts = false;  // after the samples: time out forever
  };

  explicit ScriptedSource(Script script) : script_(script) {
    const estimator::EarthModel earth(script.latitude_deg, 0.0);
    const Eigen::Matrix3d R_nb =
        estimator::rotation_from_euler(script.roll_deg * kRadPerDeg, script.pitch_deg * kRadPerDeg,
                                       script.heading_deg * kRadPerDeg);
    const Eigen::Vector3d f_b = R_nb.transpose() * (-earth.gravity_n_m_s2());
    const Eigen::Vector3d w_b = R_nb.transpose() * earth.omega_ie_n_rad_s();
    for (int i = 0; i < 3; ++i) {
      sample_.accel_m_s2[static_cast<std::size_t>(i)] = f_b[i];
      sample_.gyro_rad_s[static_cast<std::size_t>(i)] = w_b[i];
    }
    sample_.temperature_c = 40.0;
  }

  hal::ReadStatus read(hal::ImuSample& out, std::chrono::milliseconds timeout) noexcept override {
    if (script_.stall_after != 0 && delivered_ == script_.stall_after && !stalled_) {
      if (stall_end_ == std::chrono::steady_clock::time_point{}) {
        stall_end_ = std::chrono::steady_clock::now() + script_.stall;
      }
      const auto now = std::chrono::steady_clock::now();
      if (now < stall_end_) {
        std::this_thread::sleep_for(
            std::min<std::chrono::steady_clock::duration>(timeout, stall_end_ - now));
        return hal::ReadStatus::kTimeout;
      }
      stalled_ = true;
    }
    if (delivered_ >= script_.samples) {
      if (!script_.endless_timeouts) return hal::ReadStatus::kEndOfStream;
      std::this_thread::sleep_for(timeout);
      return hal::ReadStatus::kTimeout;
    }
    out = sample_;
    out.t_ns = static_cast<std::int64_t>(delivered_) * kPeriodNs;
    out.sequence = static_cast<std::uint8_t>(delivered_ % 128);
    ++delivered_;
    return hal::ReadStatus::kSample;
  }
  hal::SourceHealth health() const override {
    hal::SourceHealth h;
    h.frames_ok = delivered_;
    h.crc_errors = 3;
    // a live link that dropped once while stalled and came back
    const bool in_stall =
        script_.stall_after != 0 && delivered_ == script_.stall_after && !stalled_;
    h.device_state = in_stall ? hal::DeviceState::kStalled : hal::DeviceState::kConnected;
    h.stalls = script_.stall_after != 0 && delivered_ >= script_.stall_after ? 1 : 0;
    h.measured_rate_hz = 962.4;
    h.rate_used_hz = 962.4;
    h.over_temperature_limit_c = 75.0;
    return h;
  }
  std::string describe() const override { return "scripted static IMU"; }
  double nominal_rate_hz() const noexcept override { return 1000.0; }

 private:
  Script script_;
  hal::ImuSample sample_;
  std::uint64_t delivered_ = 0;
  bool stalled_ = false;
  std::chrono::steady_clock::time_point stall_end_{};
};

config::Config test_config(std::uint32_t domain, const std::string& sensor_id) {
  config::Config config;
  config.sensor_id = sensor_id;
  config.latitude_deg = 49.0;
  config.alignment.window_s = 2.0;
  config.domain_id = domain;
  return config;
}

/// Takes everything a reader holds, keeping only this test's sensor_id.
template <typename T>
std::vector<T> drain(dds::Reader<T>& reader, const std::string& sensor_id) {
  std::vector<T> out;
  while (reader.wait(200ms)) {
    reader.take([&](const T& sample, const dds_sample_info_t&) {
      if (sensor_id != sample.sensor_id) return;
      T copy = sample;
      copy.sensor_id = nullptr;  // owned by the loan
      if constexpr (std::is_same_v<T, gyrocompass_Health>) {
        copy.source = nullptr;
        copy.last_error = nullptr;
        copy.can_last_error = nullptr;
        copy.bit_summary = nullptr;
      }
      out.push_back(copy);
    });
  }
  return out;
}

/// A reader participant and readers of Heading, Attitude and Health with deep histories, so
/// that a synchronous run can be inspected afterwards.
struct Subscriber {
  explicit Subscriber(std::uint32_t domain)
      : participant(domain),
        heading_topic(participant, kHeadingTopic),
        attitude_topic(participant, kAttitudeTopic),
        health_topic(participant, kHealthTopic),
        heading(participant, heading_topic, latest_value_reader_qos(100000)),
        attitude(participant, attitude_topic, latest_value_reader_qos(100000)),
        health(participant, health_topic, status_reader_qos(1000)) {}
  dds::Participant participant;
  dds::Topic<gyrocompass_Heading> heading_topic;
  dds::Topic<gyrocompass_Attitude> attitude_topic;
  dds::Topic<gyrocompass_Health> health_topic;
  dds::Reader<gyrocompass_Heading> heading;
  dds::Reader<gyrocompass_Attitude> attitude;
  dds::Reader<gyrocompass_Health> health;
};

class ComponentTest : public ::testing::Test {
 protected:
  void SetUp() override { test::use_loopback_dds_config(); }

  RunSummary run(const config::Config& config, ScriptedSource::Script script) {
    Component component(config, std::make_unique<ScriptedSource>(script),
                        std::make_unique<runtime::ConsoleStatus>(false));
    return component.run();
  }
};

TEST_F(ComponentTest, PublishesHeadingAndAttitudeAtTheRateOfDeviceTime) {
  // GIVEN a 5 s static recording at 1 kHz and a 2 s window
  const std::string id = test::unique_sensor_id("pacing");
  Subscriber sub(kPacingDomain);
  // WHEN the component runs it to the end
  const RunSummary summary = run(test_config(kPacingDomain, id), {});
  // THEN it ended with the stream, ALIGNED, without publish errors
  EXPECT_TRUE(summary.end_of_stream);
  EXPECT_EQ(summary.samples_total, 5000U);
  EXPECT_EQ(summary.publish_errors, 0U);
  EXPECT_EQ(summary.solution.state, estimator::AlignmentState::kAligned);

  const auto headings = drain(sub.heading, id);
  const auto attitudes = drain(sub.attitude, id);
  // 10 Hz over 5 s of device time = 50, plus state changes and the final sample
  EXPECT_GE(headings.size(), 51U);
  EXPECT_LE(headings.size(), 54U);
  EXPECT_EQ(attitudes.size(), headings.size());
  // stamps: host time of the first sample + device time; never more than 5 s apart
  const std::int64_t first_ns = from_idl_time(headings.front().stamp);
  const std::int64_t last_ns = from_idl_time(headings.back().stamp);
  EXPECT_GE(last_ns - first_ns, 4'800'000'000);
  EXPECT_LE(last_ns - first_ns, 5'000'000'000);
  const gyrocompass_Heading& final_heading = headings.back();
  EXPECT_EQ(final_heading.state, gyrocompass_ALIGNED);
  EXPECT_NEAR(final_heading.heading_deg, 123.4, 1e-6);  // noise-free data
  EXPECT_GT(final_heading.heading_std_rad, 0.0);
  EXPECT_NEAR(final_heading.progress, 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(final_heading.window_s, 2.0);
  EXPECT_DOUBLE_EQ(final_heading.latitude_deg, 49.0);
  const gyrocompass_Attitude& final_attitude = attitudes.back();
  EXPECT_EQ(final_attitude.state, gyrocompass_ALIGNED);
  EXPECT_DOUBLE_EQ(final_attitude.yaw_rad, final_heading.heading_rad);
  EXPECT_NEAR(final_attitude.pitch_rad, 5.0 * kRadPerDeg, 1e-9);
  EXPECT_NEAR(final_attitude.roll_rad, -3.0 * kRadPerDeg, 1e-9);
  EXPECT_EQ(final_attitude.stamp.sec, final_heading.stamp.sec);
  EXPECT_EQ(final_attitude.stamp.nanosec, final_heading.stamp.nanosec);
  // honest covariance: non-zero, its yaw variance is the published heading sigma squared
  EXPECT_GT(final_attitude.covariance_rpy_rad2[0], 0.0);
  EXPECT_GT(final_attitude.covariance_rpy_rad2[4], 0.0);
  EXPECT_NEAR(final_attitude.covariance_rpy_rad2[8],
              final_heading.heading_std_rad * final_heading.heading_std_rad,
              1e-9 * final_attitude.covariance_rpy_rad2[8]);
  // states only move forward here: COLLECTING ... ALIGNED
  EXPECT_EQ(headings.front().state, gyrocompass_COLLECTING);
}

TEST_F(ComponentTest, PublishesHealthOncePerDeviceSecondAndAtTheEnd) {
  const std::string id = test::unique_sensor_id("health");
  Subscriber sub(kHealthDomain);
  const RunSummary summary = run(test_config(kHealthDomain, id), {});
  const auto reports = drain(sub.health, id);
  // t = 0, 1, 2, 3, 4 s plus the final report
  ASSERT_EQ(reports.size(), 6U);
  for (std::size_t i = 0; i + 1 < reports.size(); ++i) {
    EXPECT_EQ(reports[i].source_state, gyrocompass_SOURCE_OK) << i;
  }
  const gyrocompass_Health& last = reports.back();
  EXPECT_EQ(last.source_state, gyrocompass_SOURCE_ENDED);
  EXPECT_EQ(last.state, gyrocompass_ALIGNED);
  EXPECT_EQ(last.frames_ok, 5000U);
  EXPECT_EQ(last.crc_errors, 3U);
  EXPECT_EQ(last.samples_total, 5000U);
  EXPECT_DOUBLE_EQ(last.nominal_rate_hz, 1000.0);
  EXPECT_DOUBLE_EQ(last.temperature_c, 40.0);
  EXPECT_EQ(last.publish_errors, 0U);
  EXPECT_GT(last.published_count, 100U);
  EXPECT_EQ(summary.published_count, last.published_count + 1);  // the report counts itself after
}

TEST_F(ComponentTest, ReportsAStalledSourceOnTheWallClock) {
  const std::string id = test::unique_sensor_id("stall");
  Subscriber sub(kStallDomain);
  ScriptedSource::Script script;
  script.samples = 1000;
  script.stall_after = 500;
  script.stall = 2500ms;
  // Heading has a 0.5 s lifespan: collect it while the run goes on, not afterwards
  std::vector<gyrocompass_AlignmentState> heading_states;
  std::atomic<bool> running{true};
  std::thread collector([&] {
    while (running.load()) {
      if (!sub.heading.wait(50ms)) continue;
      sub.heading.take([&](const gyrocompass_Heading& h, const dds_sample_info_t&) {
        if (id == h.sensor_id) heading_states.push_back(h.state);
      });
    }
  });
  const RunSummary summary = run(test_config(kStallDomain, id), script);
  running.store(false);
  collector.join();
  EXPECT_TRUE(summary.end_of_stream);
  const auto reports = drain(sub.health, id);
  const auto stalled = std::count_if(reports.begin(), reports.end(), [](const auto& h) {
    return h.source_state == gyrocompass_SOURCE_STALLED;
  });
  EXPECT_GE(stalled, 1);
  EXPECT_LE(stalled, 3);
  EXPECT_EQ(reports.back().source_state, gyrocompass_SOURCE_ENDED);
  // the device link fields of the source reach Health
  for (const auto& h : reports) {
    EXPECT_EQ(h.device_state, h.source_state == gyrocompass_SOURCE_STALLED
                                  ? gyrocompass_DEVICE_STALLED
                                  : gyrocompass_DEVICE_CONNECTED);
    EXPECT_DOUBLE_EQ(h.device_rate_hz, 962.4);
    EXPECT_DOUBLE_EQ(h.rate_used_hz, 962.4);
  }
  EXPECT_EQ(reports.back().stalls, 1u);
  // AND while no data arrives, Heading goes out marked FAULT; after the stall it is not
  ASSERT_FALSE(heading_states.empty());
  EXPECT_EQ(std::count(heading_states.begin(), heading_states.end(), gyrocompass_FAULT), stalled);
  EXPECT_NE(heading_states.back(), gyrocompass_FAULT);
}

TEST_F(ComponentTest, StopEndsTheRunWithoutTheEndOfTheStream) {
  const std::string id = test::unique_sensor_id("stop");
  ScriptedSource::Script script;
  script.samples = 100;
  script.endless_timeouts = true;
  Component component(test_config(kStopDomain, id), std::make_unique<ScriptedSource>(script),
                      std::make_unique<runtime::ConsoleStatus>(false));
  std::thread stopper([&] {
    std::this_thread::sleep_for(300ms);
    component.stop();
  });
  const auto start = std::chrono::steady_clock::now();
  const RunSummary summary = component.run();
  stopper.join();
  EXPECT_FALSE(summary.end_of_stream);
  EXPECT_EQ(summary.samples_total, 100U);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 3s);
}

TEST_F(ComponentTest, SameRecordingSamePublicationsWhateverTheWallClock) {
  struct Published {
    std::int64_t offset_ns;
    int state;
    double heading_rad;
    bool operator==(const Published&) const = default;
  };
  auto record = [&](const std::string& tag) {
    const std::string id = test::unique_sensor_id(tag);
    Subscriber sub(kDeterminismDomain);
    static_cast<void>(run(test_config(kDeterminismDomain, id), {}));
    const auto headings = drain(sub.heading, id);
    std::vector<Published> out;
    out.reserve(headings.size());
    for (const auto& h : headings) {
      out.push_back({from_idl_time(h.stamp) - from_idl_time(headings.front().stamp),
                     static_cast<int>(h.state), h.heading_rad});
    }
    return out;
  };
  const auto first = record("det-a");
  const auto second = record("det-b");
  ASSERT_FALSE(first.empty());
  EXPECT_TRUE(first == second);
}

}  // namespace
}  // namespace gyrocompass::component
