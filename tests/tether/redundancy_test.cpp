// Redundant gyrocompasses (docs/qos.md, "Redundancy"): two `gyrocompass run` processes publish
// Heading for the same sensor_id with EXCLUSIVE ownership, strengths 20 and 10, on simulated
// IMUs at different latitudes (49 and 45 deg, carried in Heading.latitude_deg, so that a sample
// says exactly which one sent it) and true headings (10 and 50 deg). The stronger one starts
// first, as a primary does; the backup joins while it owns the instance. An EXCLUSIVE reader in
// the test must see only the stronger one, and the weaker one within the liveliness lease (1 s
// at 10 Hz) after the stronger stops (SIGTERM) or loses liveliness (SIGSTOP: alive as a
// process, silent on the network). Domains 174-175.

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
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
constexpr std::uint32_t kStopDomain = gyrocompass::test::domains::kRedundancyStop;
constexpr std::uint32_t kFreezeDomain = gyrocompass::test::domains::kRedundancyFreeze;
constexpr double kStrongHeadingDeg = 10.0;
constexpr double kWeakHeadingDeg = 50.0;
// The sender is told by the latitude each process was given, not by its heading estimate: the
// first estimates average a tenth of a second and can be tens of degrees off their truth.
constexpr double kStrongLatDeg = 49.0;
constexpr double kWeakLatDeg = 45.0;

enum class Sender { kStrong, kWeak, kUnknown };

Sender sender_of(const gyrocompass_Heading& h) {
  if (std::abs(h.latitude_deg - kStrongLatDeg) < 1e-9) return Sender::kStrong;
  if (std::abs(h.latitude_deg - kWeakLatDeg) < 1e-9) return Sender::kWeak;
  return Sender::kUnknown;
}

std::vector<std::string> gyrocompass_args(std::uint32_t domain, const std::string& sensor_id,
                                          double heading_deg, double lat_deg, int strength) {
  const std::string lat = std::to_string(lat_deg);
  return {kExe,
          "run",
          "--source",
          "sim://?heading=" + std::to_string(heading_deg) + "&lat=" + lat + "&duration=0",
          "--lat",
          lat,
          "--window",
          "2",
          "--domain",
          std::to_string(domain),
          "--sensor-id",
          sensor_id,
          "--set",
          "dds.ownership=exclusive",
          "--set",
          "dds.ownership_strength=" + std::to_string(strength)};
}

/// The EXCLUSIVE reader and what it saw.
class OwnershipReader {
 public:
  OwnershipReader(std::uint32_t domain, std::string sensor_id)
      : participant_(domain),
        topic_(participant_, component::kHeadingTopic),
        reader_(participant_, topic_,
                component::latest_value_reader_qos(64, component::Ownership::kExclusive)),
        sensor_id_(std::move(sensor_id)),
        listener_(dds_create_listener(&liveliness_losses_)) {
    dds_lset_liveliness_changed(
        listener_.get(), [](dds_entity_t, const dds_liveliness_changed_status_t status, void* arg) {
          if (status.not_alive_count_change > 0) static_cast<std::atomic<int>*>(arg)->fetch_add(1);
        });
    if (dds_set_listener(reader_.handle(), listener_.get()) < 0) {
      throw std::runtime_error("setting the liveliness listener of the test reader");
    }
  }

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
        const Sender s = sender_of(h);
        ++counts_[static_cast<int>(s)];
        if (s == wanted) seen = true;
      });
      if (seen) return now;
    }
    return std::nullopt;
  }

  /// Reads for `span`, counting by sender.
  void watch(std::chrono::milliseconds span) { (void)first_from(Sender::kUnknown, span); }

  /// Reads, counting by sender, until `writers` writers are matched (true) or `limit` passed.
  bool watch_until_matched(std::uint32_t writers, std::chrono::milliseconds limit) {
    const auto end = Clock::now() + limit;
    while (Clock::now() < end) {
      if (reader_.matched_writers() >= writers) return true;
      watch(50ms);
    }
    return false;
  }

  /// Clears the counts and the count of liveliness losses.
  void reset_counts() {
    counts_ = {0, 0, 0};
    liveliness_losses_.store(0);
  }
  [[nodiscard]] int count(Sender s) const { return counts_[static_cast<int>(s)]; }

  /// How often a matched writer lost liveliness at this reader since reset_counts(). A writer
  /// whose lease lapsed gives up ownership of its instances (the reader's history cache clears
  /// the live owner), so a weaker sample may then be delivered until the stronger one writes
  /// again: correct DDS behaviour, not a fault. Counted by a listener, as the status counters
  /// are net (a loss and a recovery between two reads add up to no change).
  [[nodiscard]] int liveliness_losses() const { return liveliness_losses_.load(); }

 private:
  // Declared first so that it outlives the reader whose listener increments it.
  std::atomic<int> liveliness_losses_{0};
  Participant participant_;
  Topic<gyrocompass_Heading> topic_;
  Reader<gyrocompass_Heading> reader_;
  std::string sensor_id_;
  std::array<int, 3> counts_{0, 0, 0};
  struct ListenerDelete {
    void operator()(dds_listener_t* l) const { dds_delete_listener(l); }
  };
  std::unique_ptr<dds_listener_t, ListenerDelete> listener_;
};

// The lease of Heading at 10 Hz (topic_qos.hpp navigation_timing) and the slack allowed for
// Cyclone's lease check and the reader's 20 ms poll.
constexpr auto kLease = 1000ms;
constexpr auto kSlack = 500ms;

void expect_failover(std::uint32_t domain, int stop_signal, const char* tag) {
  const std::string id = test::unique_sensor_id(tag);
  OwnershipReader reader(domain, id);
  // GIVEN the stronger one publishes and the reader follows it
  test::ChildProcess strong(gyrocompass_args(domain, id, kStrongHeadingDeg, kStrongLatDeg, 20));
  ASSERT_TRUE(reader.first_from(Sender::kStrong, 15s).has_value()) << strong.stderr_text();
  // AND the weaker one joins and publishes too
  reader.reset_counts();
  test::ChildProcess weak(gyrocompass_args(domain, id, kWeakHeadingDeg, kWeakLatDeg, 10));
  ASSERT_TRUE(reader.watch_until_matched(2, 15s)) << weak.stderr_text();
  reader.watch(2000ms);
  // THEN only the stronger one is delivered (at least 2 s of it at 10 Hz), unless its
  // lease lapsed at the reader meanwhile: on a loaded machine (a sanitized build, the whole
  // suite in parallel) a process can stall past the 1 s lease, and then the weaker writer's
  // sample is rightly delivered until the stronger one is back.
  const int losses = reader.liveliness_losses();
  EXPECT_GE(reader.count(Sender::kStrong), 15);
  if (losses == 0) {
    EXPECT_EQ(reader.count(Sender::kWeak), 0);
  } else {
    std::printf(
        "%s: the stronger writer lost liveliness %d time(s) in the steady window; "
        "%d sample(s) of the weaker one delivered meanwhile\n",
        tag, losses, reader.count(Sender::kWeak));
  }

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
  // AND both exit 0 once stopped: a crash or a sanitizer report in either fails the test
  if (stop_signal == SIGSTOP) {
    strong.send_signal(SIGCONT);
    strong.send_signal(SIGTERM);
  }
  weak.send_signal(SIGTERM);
  for (test::ChildProcess* child : {&strong, &weak}) {
    const std::optional<int> code = child->wait_for(20s);
    ASSERT_TRUE(code.has_value()) << "did not stop: " << child->stderr_text();
    EXPECT_EQ(*code, 0) << child->stderr_text();
  }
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
