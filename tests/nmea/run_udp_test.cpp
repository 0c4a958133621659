// End to end: `gyrocompass run` plays a simulated recording with NMEA output to a UDP port on
// 127.0.0.1; the test receives the datagrams, checks every checksum with its own parser, and the
// values before and after ALIGNED. DDS domains from tests/component/support/dds_domains.hpp
// (loopback configuration).

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "nmea_parser.hpp"
#include "support/child_process.hpp"
#include "support/dds_test_config.hpp"
#include "udp_receiver.hpp"

namespace gyrocompass::nmea {
namespace {

using namespace std::chrono_literals;

const std::string kExe = GYROCOMPASS_EXE;
constexpr double kHeadingDeg = 123.4;
constexpr double kPitchDeg = 5.0;
constexpr double kRollDeg = -3.0;

class NmeaRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ::gyrocompass::test::use_loopback_dds_config();
    dir_ = new std::filesystem::path(::gyrocompass::test::make_temp_dir("nmea-e2e"));
    recording_ = new std::string((*dir_ / "static.kvh").string());
    // 25 s static recording; with a 10 s window: sigma = 0.76 * sqrt(30 / 10) = 1.3 deg at
    // 1 sigma, so the run uses a low-noise IMU (ARW 0.003 deg/sqrt(h): 0.33 deg); the heading
    // is checked against 3 times the sigma the component reports in $PGYRO.
    const auto r = ::gyrocompass::test::run_process(
        {kExe, "simulate", "--out", *recording_, "--heading", "123.4", "--pitch", "5", "--roll",
         "-3", "--lat", "49", "--seed", "3", "--arw", "0.003", "--duration", "25"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete recording_;
    delete dir_;
  }

  /// Runs the component with NMEA to the receiver and returns every datagram it sent.
  static std::vector<std::string> run(int domain, const std::string& when_not_aligned) {
    test::UdpReceiver rx;
    ::gyrocompass::test::ChildProcess child(
        {kExe,          "run",
         "--source",    "file://" + *recording_ + "?speed=20",
         "--domain",    std::to_string(domain),
         "--lat",       "49",
         "--window",    "10",
         "--sensor-id", ::gyrocompass::test::unique_sensor_id("nmea"),
         "--set",       "noise.gyro_arw_deg_sqrt_h=0.003",
         "--set",       "nmea.enabled=true",
         "--set",       "nmea.destination=udp://127.0.0.1:" + std::to_string(rx.port()),
         "--set",       "nmea.rate_hz=2",
         "--set",       "nmea.when_not_aligned=" + when_not_aligned});
    std::vector<std::string> datagrams;
    const auto deadline = std::chrono::steady_clock::now() + 60s;
    while (std::chrono::steady_clock::now() < deadline) {
      if (auto d = rx.receive(200)) {
        datagrams.push_back(*d);
      } else if (!child.running()) {
        break;
      }
    }
    const std::optional<int> exit_code = child.wait_for(5s);
    EXPECT_EQ(exit_code, 0) << child.stderr_text();
    return datagrams;
  }

  static inline std::filesystem::path* dir_ = nullptr;
  static inline std::string* recording_ = nullptr;
};

struct Group {
  std::optional<test::Parsed> hdt, phtro, pgyro;
};

/// Every datagram one valid sentence; grouped at each PGYRO (the last of a group).
std::vector<Group> groups_of(const std::vector<std::string>& datagrams) {
  std::vector<Group> groups;
  Group g;
  for (const std::string& d : datagrams) {
    const auto p = test::parse(d);
    EXPECT_TRUE(p) << "not a valid NMEA sentence (framing or checksum): " << d;
    if (!p) continue;
    EXPECT_EQ(d.substr(d.size() - 2), "\r\n");
    if (p->address == "HEHDT") g.hdt = p;
    if (p->address == "PHTRO") g.phtro = p;
    if (p->address == "PGYRO") {
      g.pgyro = p;
      groups.push_back(g);
      g = Group{};
    }
  }
  return groups;
}

double signed_angle(const test::Parsed& phtro, std::size_t value, const char* positive) {
  const double v = std::stod(phtro.fields.at(value));
  return phtro.fields.at(value + 1) == positive ? v : -v;
}

TEST_F(NmeaRun, InvalidPolicySendsEmptyHeadingUntilAlignedThenTheTrueHeading) {
  const std::vector<Group> groups =
      groups_of(run(gyrocompass::test::domains::kNmeaRunInvalid, "invalid"));
  // 25 s of device time at 2 Hz: ~50 groups (+ the final state).
  ASSERT_GE(groups.size(), 45U);
  std::size_t before = 0;
  std::size_t after = 0;
  for (const Group& g : groups) {
    ASSERT_TRUE(g.hdt && g.phtro && g.pgyro);
    ASSERT_EQ(g.hdt->fields.size(), 2U);
    EXPECT_EQ(g.hdt->fields[1], "T");
    const bool aligned = g.pgyro->fields.at(0) == "ALIGNED";
    EXPECT_EQ(g.pgyro->fields.at(1), aligned ? "A" : "V");
    if (!aligned) {
      ++before;
      EXPECT_EQ(g.hdt->fields[0], "") << "heading sent while " << g.pgyro->fields[0];
      continue;
    }
    ++after;
    ASSERT_FALSE(g.hdt->fields[0].empty());
    ASSERT_FALSE(g.pgyro->fields.at(2).empty());  // the predicted heading sigma
    const double sigma_deg = std::stod(g.pgyro->fields.at(2));
    // The model's sigma for ARW 0.003 deg/sqrt(h), 10 s, 49 deg: 0.33 deg.
    EXPECT_GT(sigma_deg, 0.2);
    EXPECT_LT(sigma_deg, 0.5);
    EXPECT_NEAR(std::stod(g.hdt->fields[0]), kHeadingDeg, 3.0 * sigma_deg);
    EXPECT_NEAR(signed_angle(*g.phtro, 0, "M"), kPitchDeg, 0.1);
    EXPECT_NEAR(signed_angle(*g.phtro, 2, "T"), kRollDeg, 0.1);
    EXPECT_EQ(g.pgyro->fields.at(3), "100");
  }
  // 10 s window: ~20 groups before ALIGNED, ~30 after.
  EXPECT_GE(before, 15U);
  EXPECT_GE(after, 25U);
}

TEST_F(NmeaRun, SilentPolicySendsNoHeadingBeforeAligned) {
  const std::vector<Group> groups =
      groups_of(run(gyrocompass::test::domains::kNmeaRunSilent, "silent"));
  ASSERT_GE(groups.size(), 45U);
  std::size_t before = 0;
  for (const Group& g : groups) {
    ASSERT_TRUE(g.pgyro);
    const bool aligned = g.pgyro->fields.at(0) == "ALIGNED";
    if (!aligned) {
      ++before;
      EXPECT_FALSE(g.hdt) << "HDT sent while " << g.pgyro->fields[0];
    } else {
      ASSERT_TRUE(g.hdt);
      ASSERT_FALSE(g.pgyro->fields.at(2).empty());
      EXPECT_NEAR(std::stod(g.hdt->fields.at(0)), kHeadingDeg,
                  3.0 * std::stod(g.pgyro->fields.at(2)));
    }
  }
  EXPECT_GE(before, 15U);
}

}  // namespace
}  // namespace gyrocompass::nmea
