// Redundant gyrocompasses (docs/qos.md, "Redundancy"): two `gyrocompass run` processes publish
// Heading for the same sensor_id with EXCLUSIVE ownership, strengths 20 and 10, on simulated
// IMUs at different true headings (10 deg and 50 deg) so that a sample says which one sent it.
// An EXCLUSIVE reader in the test must see only the stronger one, and the weaker one within the
// liveliness lease (1 s at 10 Hz) after the stronger stops (SIGTERM) or loses liveliness
// (SIGSTOP: alive as a process, silent on the network). Domains 174-175.

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/reader.hpp"
#include "gyrocompass/component/dds/topic.hpp"
#include "gyrocompass/component/topic_qos.hpp"
#include "gyrocompass/component/topic_types.hpp"
#include "support/child_process.hpp"
#include "support/dds_test_config.hpp"

namespace gyrocompass {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using component::dds::Participant;
using component::dds::Reader;
using component::dds::Topic;

const std::string kExe = GYROCOMPASS_EXE;
constexpr std::uint32_t kStopDomain = 174;
constexpr std::uint32_t kFreezeDomain = 175;
constexpr double kStrongHeadingDeg = 10.0;
constexpr double kWeakHeadingDeg = 50.0;
// Headings of the two simulated IMUs are 40 deg apart; a running estimate is within a few
// degrees of its truth after the first blocks, so 15 deg tells them apart without doubt.
constexpr double kTellApartDeg = 15.0;

double heading_error_deg(double a_deg, double b_deg) {
  return std::abs(std::fmod(a_deg - b_deg + 540.0, 360.0) - 180.0);
}

enum class Sender { kStrong, kWeak, kUnknown };

Sender sender_of(double heading_deg) {
  if (heading_error_deg(heading_deg, kStrongHeadingDeg) < kTellApartDeg) return Sender::kStrong;
  if (heading_error_deg(heading_deg, kWeakHeadingDeg) < kTellApartDeg) return Sender::kWeak;
  return Sender::kUnknown;
}

std::vector<std::string> gyrocompass_args(std::uint32_t domain, const std::string& sensor_id,
                                          double heading_deg, int strength) {
  return {kExe,          "run",
          "--source",    "sim://?heading=" + std::to_string(heading_deg) + "&duration=0",
          "--window",    "2",
          "--domain",    std::to_string(domain),
          "--sensor-id", sensor_id,
          "--set",       "dds.ownership=exclusive",
          "--set",       "dds.ownership_strength=" + std::to_string(strength)};
}

/// The EXCLUSIVE reader and what it saw.
class OwnershipReader {
 public:
  OwnershipReader(std::uint32_t domain, std::string sensor_id)
      : participant_(domain),
        topic_(participant_, component::kHeadingTopic),
        reader_(participant_, topic_,
                component::latest_value_reader_qos(64, component::Ownership::kExclusive)),
        sensor_id_(std::move(sensor_id)) {}

  /// Reads for at most `limit`; returns the time of the first sample from `wanted` (counting
  /// every sample by sender on the way), nullopt if none came.
  std::optional<Clock::time_point> first_from(Sender wanted, std::chrono::milliseconds limit) {
    const auto end = Clock::now() + limit;
    while (Clock::now() < end) {
      if (!reader_.wait(20ms)) continue;
      const auto now = Clock::now();
      bool seen = false;
      reader_.take([&](const gyrocompass_Heading& h, const dds_sample_info_t&) {
        if (sensor_id_ != h.sensor_id) return;
        const Sender s = sender_of(h.heading_deg);
        ++counts_[static_cast<int>(s)];
        if (s == wanted) seen = true;
      });
      if (seen) return now;
    }
    return std::nullopt;
  }

  /// Reads for `span`, counting by sender.
  void watch(std::chrono::milliseconds span) { (void)first_from(Sender::kUnknown, span); }

  void reset_counts() { counts_ = {0, 0, 0}; }
  [[nodiscard]] int count(Sender s) const { return counts_[static_cast<int>(s)]; }

 private:
  Participant participant_;
  Topic<gyrocompass_Heading> topic_;
  Reader<gyrocompass_Heading> reader_;
  std::string sensor_id_;
  std::array<int, 3> counts_{0, 0, 0};
};

// The lease of Heading at 10 Hz (topic_qos.hpp navigation_timing) and the slack allowed for
// Cyclone's lease check and the reader's 20 ms poll.
constexpr auto kLease = 1000ms;
constexpr auto kSlack = 500ms;

void expect_failover(std::uint32_t domain, int stop_signal, const char* tag) {
  const std::string id = test::unique_sensor_id(tag);
  OwnershipReader reader(domain, id);
  test::ChildProcess strong(gyrocompass_args(domain, id, kStrongHeadingDeg, 20));
  test::ChildProcess weak(gyrocompass_args(domain, id, kWeakHeadingDeg, 10));

  // GIVEN both publish and the reader follows the stronger one
  ASSERT_TRUE(reader.first_from(Sender::kStrong, 15s).has_value())
      << strong.stderr_text() << weak.stderr_text();
  ASSERT_TRUE(weak.running()) << weak.stderr_text();
  reader.reset_counts();
  reader.watch(2000ms);
  // THEN only the stronger one is delivered (about 20 samples in 2 s at 10 Hz)
  EXPECT_GE(reader.count(Sender::kStrong), 15);
  EXPECT_EQ(reader.count(Sender::kWeak), 0);

  // WHEN the stronger one stops / loses liveliness
  const auto t0 = Clock::now();
  strong.send_signal(stop_signal);
  const auto t1 = reader.first_from(Sender::kWeak, 5000ms);
  ASSERT_TRUE(t1.has_value()) << "the reader never followed the weaker gyrocompass";
  const auto switch_ms = std::chrono::duration_cast<std::chrono::milliseconds>(*t1 - t0);
  ::testing::Test::RecordProperty("switch_ms", static_cast<int>(switch_ms.count()));
  std::printf("%s: reader followed the weaker gyrocompass %lld ms after the signal\n", tag,
              static_cast<long long>(switch_ms.count()));
  // THEN the reader follows the weaker one within the lease
  EXPECT_LE(switch_ms, kLease + kSlack);
  // AND keeps following it
  reader.reset_counts();
  reader.watch(1000ms);
  EXPECT_GE(reader.count(Sender::kWeak), 7);
  EXPECT_EQ(reader.count(Sender::kStrong), 0);
  if (stop_signal == SIGSTOP) strong.send_signal(SIGCONT);
}

TEST(Redundancy, ReaderFollowsTheWeakerWhenTheStrongerStops) {
  test::use_loopback_dds_config();
  expect_failover(kStopDomain, SIGTERM, "redundancy-stop");
}

TEST(Redundancy, ReaderFollowsTheWeakerWhenTheStrongerLosesLiveliness) {
  test::use_loopback_dds_config();
  expect_failover(kFreezeDomain, SIGSTOP, "redundancy-freeze");
}

}  // namespace
}  // namespace gyrocompass
