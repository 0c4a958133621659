// End to end: `gyrocompass simulate` writes a KVH recording, `gyrocompass run` plays it back as
// a child process and publishes on DDS, and a Cyclone DDS reader in this test checks what
// arrives. Every test has its own domain (support/dds_domains.hpp) and sensor_id.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "gyrocompass/component/attitude_message.hpp"
#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/reader.hpp"
#include "gyrocompass/component/dds/topic.hpp"
#include "gyrocompass/component/idl_time.hpp"
#include "gyrocompass/component/publisher.hpp"
#include "gyrocompass/component/topic_qos.hpp"
#include "gyrocompass/component/topic_types.hpp"
#include "gyrocompass/estimator/alignment/triad.hpp"
#include "gyrocompass/runtime/stamp_clock.hpp"
#include "support/child_process.hpp"
#include "support/dds_test_config.hpp"

namespace gyrocompass {
namespace {

using namespace std::chrono_literals;
using component::dds::Participant;
using component::dds::Reader;
using component::dds::Topic;

const std::string kExe = GYROCOMPASS_EXE;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

constexpr std::uint32_t kRunDomain = gyrocompass::test::domains::kE2eRun;
constexpr std::uint32_t kFilterDomain = gyrocompass::test::domains::kE2eFilter;
constexpr std::uint32_t kNorthFindingDomain = gyrocompass::test::domains::kE2eNorthFinding;
constexpr std::uint32_t kEchoDomain = gyrocompass::test::domains::kE2eEcho;
constexpr std::uint32_t kSignalDomain = gyrocompass::test::domains::kE2eSignal;
constexpr std::uint32_t kMaxAgeDomain = gyrocompass::test::domains::kE2eMaxAge;
constexpr std::uint32_t kEchoTableDomain = gyrocompass::test::domains::kE2eEchoTable;

double angle_between_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const double c = std::clamp(((a.transpose() * b).trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c) / kRadPerDeg;
}

double heading_error_deg(double a_deg, double b_deg) {
  return std::abs(std::fmod(a_deg - b_deg + 540.0, 360.0) - 180.0);
}

class EndToEnd : public ::testing::Test {
 protected:
  void SetUp() override {
    test::use_loopback_dds_config();
    dir_ = test::make_temp_dir("e2e");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string simulate(const std::string& name, const std::vector<std::string>& options) {
    std::string out = (dir_ / name).string();
    std::vector<std::string> args{kExe, "simulate", "--out", out, "--format", "kvh"};
    args.insert(args.end(), options.begin(), options.end());
    const test::ProcessResult r = test::run_process(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out;
  }

  std::filesystem::path dir_;
};

/// Collects this test's samples from a reader, copying what outlives the loan.
template <typename T>
void collect(Reader<T>& reader, const std::string& sensor_id, std::vector<T>& out) {
  reader.take([&](const T& sample, const dds_sample_info_t&) {
    if (sample.sensor_id == nullptr || sensor_id != sample.sensor_id) return;
    T copy = sample;
    copy.sensor_id = nullptr;
    if constexpr (std::is_same_v<T, gyrocompass_Health>) {
      copy.source = nullptr;
      copy.last_error = nullptr;
    }
    out.push_back(copy);
  });
}

TEST_F(EndToEnd, RunPublishesTheAlignedHeadingAndAConsistentAttitude) {
  // GIVEN a 130 s static recording of a KVH 1750-class IMU (heading 123.4, pitch 5, roll -3,
  // 49 deg N) and a 120 s window: sigma = 0.76 deg * sqrt(30 / 120) = 0.38 deg, so "within
  // 1 deg of the truth" is a 2.6-sigma check whatever the noise draw
  const std::string recording =
      simulate("static.kvh", {"--heading", "123.4", "--pitch", "5", "--roll", "-3", "--lat", "49",
                              "--seed", "11", "--duration", "130"});
  const Eigen::Matrix3d R_nb_truth =
      estimator::rotation_from_euler(-3.0 * kRadPerDeg, 5.0 * kRadPerDeg, 123.4 * kRadPerDeg);
  // and a subscriber on the test's domain
  const std::string id = test::unique_sensor_id("run");
  Participant participant(kRunDomain);
  Topic<gyrocompass_Heading> heading_topic(participant, component::kHeadingTopic);
  Topic<gyrocompass_Attitude> attitude_topic(participant, component::kAttitudeTopic);
  Topic<gyrocompass_Health> health_topic(participant, component::kHealthTopic);
  Reader<gyrocompass_Heading> heading_reader(participant, heading_topic,
                                             component::latest_value_reader_qos(1000));
  Reader<gyrocompass_Attitude> attitude_reader(participant, attitude_topic,
                                               component::latest_value_reader_qos(1000));
  Reader<gyrocompass_Health> health_reader(participant, health_topic,
                                           component::status_reader_qos(100));

  // WHEN the component plays it back at 50x as a child process
  test::ChildProcess child({kExe, "run", "--method", "triad", "--source",
                            "file://" + recording + "?speed=50", "--domain",
                            std::to_string(kRunDomain), "--lat", "49", "--window", "120",
                            "--sensor-id", id});
  std::vector<gyrocompass_Heading> headings;
  std::vector<gyrocompass_Attitude> attitudes;
  std::vector<gyrocompass_Health> reports;
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  auto drain = [&] {
    collect(heading_reader, id, headings);
    collect(attitude_reader, id, attitudes);
    collect(health_reader, id, reports);
  };
  while (child.running() && std::chrono::steady_clock::now() < deadline) {
    static_cast<void>(heading_reader.wait(50ms));
    drain();
  }
  const std::optional<int> exit_code = child.wait_for(5s);
  for (int i = 0; i < 5; ++i) {
    std::this_thread::sleep_for(50ms);
    drain();
  }

  // THEN the child exits 0
  ASSERT_TRUE(exit_code.has_value()) << "still running\n" << child.stderr_text();
  EXPECT_EQ(*exit_code, 0) << child.stderr_text();
  EXPECT_NE(child.stderr_text().find("final: ALIGNED"), std::string::npos) << child.stderr_text();
  // and an ALIGNED Heading arrived within 1 deg of the truth
  ASSERT_FALSE(headings.empty()) << child.stderr_text();
  const gyrocompass_Heading& last = headings.back();
  EXPECT_EQ(last.state, gyrocompass_ALIGNED);
  EXPECT_LT(heading_error_deg(last.heading_deg, 123.4), 1.0) << last.heading_deg;
  const double sigma_deg = last.heading_std_rad / kRadPerDeg;
  EXPECT_NEAR(sigma_deg, 0.38, 0.03);
  EXPECT_NEAR(last.progress, 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(last.window_s, 120.0);
  EXPECT_EQ(last.samples, 120000U);
  // and every Attitude agrees with the Heading of the same stamp
  std::map<std::int64_t, gyrocompass_Heading> by_stamp;
  for (const auto& h : headings) by_stamp[component::from_idl_time(h.stamp)] = h;
  std::size_t paired = 0;
  std::size_t aligned_pairs = 0;
  for (const auto& a : attitudes) {
    const auto it = by_stamp.find(component::from_idl_time(a.stamp));
    if (it == by_stamp.end()) continue;
    ++paired;
    const gyrocompass_Heading& h = it->second;
    EXPECT_EQ(a.state, h.state);
    EXPECT_DOUBLE_EQ(a.yaw_rad, h.heading_rad);
    // the quaternion is the rotation of the published Euler angles
    const Eigen::Matrix3d R_q = component::rotation_nb(a);
    const Eigen::Matrix3d R_euler =
        estimator::rotation_from_euler(a.roll_rad, a.pitch_rad, a.yaw_rad);
    EXPECT_LT((R_q - R_euler).norm(), 1e-9);
    if (a.state != gyrocompass_ALIGNED) continue;
    ++aligned_pairs;
    // the whole attitude is within 3 sigma of the truth (heading dominates)
    EXPECT_LT(angle_between_deg(R_q, R_nb_truth), 3.0 * sigma_deg);
    EXPECT_NEAR(a.pitch_rad / kRadPerDeg, 5.0, 0.05);
    EXPECT_NEAR(a.roll_rad / kRadPerDeg, -3.0, 0.05);
    EXPECT_NEAR(a.covariance_rpy_rad2[8], h.heading_std_rad * h.heading_std_rad,
                1e-9 * a.covariance_rpy_rad2[8]);
    EXPECT_GT(a.covariance_rpy_rad2[0], 0.0);
    EXPECT_GT(a.covariance_rpy_rad2[4], 0.0);
  }
  EXPECT_GT(paired, 0U);
  EXPECT_GT(aligned_pairs, 0U);
  // and the final Health says the stream ended cleanly
  ASSERT_FALSE(reports.empty());
  const gyrocompass_Health& health = reports.back();
  EXPECT_EQ(health.source_state, gyrocompass_SOURCE_ENDED);
  EXPECT_EQ(health.frames_ok, 130000U);
  EXPECT_EQ(health.crc_errors, 0U);
  EXPECT_EQ(health.publish_errors, 0U);
  EXPECT_DOUBLE_EQ(health.nominal_rate_hz, 1000.0);
}

TEST_F(EndToEnd, EchoPrintsWhatRunPublishes) {
  const std::string recording = simulate("echo.kvh", {"--heading", "42", "--duration", "12"});
  const std::string id = test::unique_sensor_id("echo");
  test::ChildProcess echo({kExe, "echo", "--topic", "Heading", "--count", "3", "--timeout", "30",
                           "--domain", std::to_string(kEchoDomain)});
  std::this_thread::sleep_for(500ms);  // let echo's reader exist before the writer
  test::ChildProcess run({kExe, "run", "--source", "file://" + recording + "?speed=5", "--domain",
                          std::to_string(kEchoDomain), "--window", "10", "--sensor-id", id});
  const std::optional<int> echo_code = echo.wait_for(40s);
  ASSERT_TRUE(echo_code.has_value());
  EXPECT_EQ(*echo_code, 0) << echo.stderr_text();
  std::istringstream lines(echo.stdout_text());
  std::string line;
  int count = 0;
  while (std::getline(lines, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    EXPECT_EQ(j.at("sensor_id"), id);
    EXPECT_TRUE(j.contains("heading_deg"));
    EXPECT_TRUE(j.at("state").is_string());
    ++count;
  }
  EXPECT_EQ(count, 3);
  const std::optional<int> run_code = run.wait_for(30s);
  ASSERT_TRUE(run_code.has_value());
  EXPECT_EQ(*run_code, 0) << run.stderr_text();
}

// echo for people: any-case topic, chosen fields, a table with a header and aligned columns.
TEST_F(EndToEnd, EchoPrintsATableOfTheChosenFields) {
  const std::string recording = simulate("table.kvh", {"--heading", "42", "--duration", "12"});
  const std::string id = test::unique_sensor_id("table");
  test::ChildProcess echo({kExe, "echo", "--topic", "heading", "--format", "TABLE", "--fields",
                           "sensor_id,state,heading_deg", "--count", "3", "--timeout", "60",
                           "--domain", std::to_string(kEchoTableDomain)});
  std::this_thread::sleep_for(500ms);
  test::ChildProcess run({kExe, "run", "--source", "file://" + recording + "?speed=5", "--domain",
                          std::to_string(kEchoTableDomain), "--window", "10", "--sensor-id", id});
  const std::optional<int> echo_code = echo.wait_for(70s);
  ASSERT_TRUE(echo_code.has_value());
  EXPECT_EQ(*echo_code, 0) << echo.stderr_text();
  std::istringstream lines(echo.stdout_text());
  std::string header;
  ASSERT_TRUE(std::getline(lines, header)) << echo.stdout_text();
  const std::size_t state_col = header.find("state");
  const std::size_t heading_col = header.find("heading_deg");
  EXPECT_EQ(header.rfind("sensor_id", 0), 0U) << header;
  ASSERT_NE(state_col, std::string::npos) << header;
  ASSERT_NE(heading_col, std::string::npos) << header;
  std::string line;
  int count = 0;
  while (std::getline(lines, line)) {
    EXPECT_EQ(line.rfind(id + " ", 0), 0U) << line;
    ASSERT_GT(line.size(), heading_col) << line;
    EXPECT_NE(line[state_col], ' ') << line;
    EXPECT_EQ(line[state_col - 1], ' ') << line;
    const double heading = std::stod(line.substr(heading_col));
    EXPECT_GE(heading, 0.0);
    EXPECT_LT(heading, 360.0);
    ++count;
  }
  EXPECT_EQ(count, 3) << echo.stdout_text();
  const std::optional<int> run_code = run.wait_for(30s);
  ASSERT_TRUE(run_code.has_value());
}

TEST_F(EndToEnd, EchoWithMaxAgeDropsASampleStampedTooLongAgo) {
  // GIVEN echo with a 500 ms age limit, and a writer of the component's Heading QoS
  test::ChildProcess echo({kExe, "echo", "--topic", "Heading", "--count", "1", "--timeout", "20",
                           "--max-age-ms", "500", "--domain", std::to_string(kMaxAgeDomain)});
  component::Publisher publisher(component::PublisherSettings{.domain_id = kMaxAgeDomain});
  const auto matched = std::chrono::steady_clock::now() + 15s;
  while (publisher.status().heading.matched_readers == 0 &&
         std::chrono::steady_clock::now() < matched) {
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_EQ(publisher.status().heading.matched_readers, 1U) << echo.stderr_text();
  // WHEN a Heading stamped 2 s ago (what a queueing tether delivers; DDS lifespan counts from
  // reception, so DDS itself hands it over) and then a fresh one are written
  const std::string id = test::unique_sensor_id("max-age");
  gyrocompass_Heading msg{};
  msg.sensor_id = const_cast<char*>(id.c_str());
  msg.state = gyrocompass_ALIGNED;
  msg.heading_deg = 11.0;
  msg.stamp = component::to_idl_time(runtime::wall_clock_ns() - 2'000'000'000);
  ASSERT_TRUE(publisher.publish(msg));
  std::this_thread::sleep_for(200ms);
  msg.heading_deg = 22.0;
  msg.stamp = component::to_idl_time(runtime::wall_clock_ns());
  ASSERT_TRUE(publisher.publish(msg));
  // THEN echo prints only the fresh one and says on stderr that it dropped one
  const std::optional<int> code = echo.wait_for(25s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0) << echo.stderr_text();
  std::istringstream lines(echo.stdout_text());
  std::string line;
  ASSERT_TRUE(std::getline(lines, line)) << echo.stderr_text();
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(line).at("heading_deg").get<double>(), 22.0);
  EXPECT_FALSE(std::getline(lines, line));
  EXPECT_NE(echo.stderr_text().find("dropped 1 sample(s) older than 500 ms"), std::string::npos)
      << echo.stderr_text();
}

class SignalStop : public EndToEnd, public ::testing::WithParamInterface<int> {};

TEST_P(SignalStop, RunStopsCleanlyAndExitsZero) {
  // An endless real-time simulator: only a signal ends the run.
  test::ChildProcess run(
      {kExe, "run", "--source", "sim://?duration=0", "--domain",
       std::to_string(GetParam() == SIGINT ? kSignalDomain
                                           : gyrocompass::test::domains::kE2eSignalTerm),
       "--sensor-id", test::unique_sensor_id("signal")});
  std::this_thread::sleep_for(1500ms);
  ASSERT_TRUE(run.running()) << run.stderr_text();
  run.send_signal(GetParam());
  const std::optional<int> code = run.wait_for(10s);
  ASSERT_TRUE(code.has_value()) << "did not stop\n" << run.stderr_text();
  EXPECT_EQ(*code, 0) << run.stderr_text();
  EXPECT_NE(run.stderr_text().find("final: COLLECTING"), std::string::npos) << run.stderr_text();
  EXPECT_NE(run.stderr_text().find("stopped"), std::string::npos) << run.stderr_text();
}

INSTANTIATE_TEST_SUITE_P(SigintAndSigterm, SignalStop, ::testing::Values(SIGINT, SIGTERM),
                         [](const auto& param_info) {
                           return std::string(param_info.param == SIGINT ? "SIGINT" : "SIGTERM");
                         });

TEST_F(EndToEnd, ALateJoiningReaderGetsTheLatestHealth) {
  const std::string id = test::unique_sensor_id("late");
  const std::uint32_t domain = gyrocompass::test::domains::kE2eLateJoinerEcho;
  test::ChildProcess run({kExe, "run", "--source", "sim://?duration=0", "--domain",
                          std::to_string(domain), "--sensor-id", id});
  std::this_thread::sleep_for(2500ms);
  ASSERT_TRUE(run.running()) << run.stderr_text();
  // Created long after the last report was written: TRANSIENT_LOCAL delivers it on matching.
  const std::int64_t reader_created_ns = runtime::wall_clock_ns();
  Participant participant(domain);
  Topic<gyrocompass_Health> topic(participant, component::kHealthTopic);
  Reader<gyrocompass_Health> reader(participant, topic, component::status_reader_qos());
  std::vector<gyrocompass_Health> reports;
  const auto start = std::chrono::steady_clock::now();
  while (reports.empty() && std::chrono::steady_clock::now() - start < 5s) {
    if (reader.wait(50ms)) collect(reader, id, reports);
  }
  const auto waited = std::chrono::steady_clock::now() - start;
  run.send_signal(SIGTERM);
  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports.front().source_state, gyrocompass_SOURCE_OK);
  EXPECT_GT(reports.front().frames_ok, 1000U);
  // The stored report, not the next 1 Hz one: it was made (host wall clock, its stamp) before
  // this reader existed. A condition, not a time limit: discovery on a loaded machine may take
  // longer than the 1 s period, and the report is still the stored one.
  EXPECT_LT(component::from_idl_time(reports.front().stamp), reader_created_ns)
      << "waited " << std::chrono::duration_cast<std::chrono::milliseconds>(waited).count()
      << " ms";
  EXPECT_EQ(run.wait_for(10s).value_or(-1), 0) << run.stderr_text();
}

TEST_F(EndToEnd, RunWithTheFilterOnASwayingBaseShowsAlignedOnEcho) {
  // GIVEN run --method filter on the sway, simulated live at 10 x real time
  const std::string id = test::unique_sensor_id("filter");
  test::ChildProcess echo({kExe, "echo", "--topic", "Heading", "--timeout", "180", "--domain",
                           std::to_string(kFilterDomain)});
  test::ChildProcess run(
      {kExe, "run", "--method", "filter", "--window", "10", "--lat", "49", "--domain",
       std::to_string(kFilterDomain), "--sensor-id", id, "--source",
       "sim://?heading=75&sway_roll=2,7&sway_pitch=1,9&heave=0.3,6&lever_arm=0.4,0.3,-0.98&"
       "speed=10&duration=0&seed=3"});
  // WHEN echo prints its Heading samples
  // THEN one of them says ALIGNED, near the simulated heading (waits on the output, no sleep)
  std::optional<nlohmann::json> aligned;
  const auto until = std::chrono::steady_clock::now() + 150s;
  while (!aligned && std::chrono::steady_clock::now() < until && echo.running()) {
    std::istringstream lines(echo.stdout_text());
    for (std::string line; std::getline(lines, line);) {
      if (line.find("ALIGNED") == std::string::npos) continue;
      const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
      if (j.is_object() && j.value("sensor_id", "") == id && j.value("state", "") == "ALIGNED") {
        aligned = j;
        break;
      }
    }
    if (!aligned) std::this_thread::sleep_for(200ms);
  }
  run.send_signal(SIGTERM);
  echo.send_signal(SIGTERM);
  ASSERT_TRUE(aligned.has_value())
      << "run: " << run.stderr_text() << "\necho: " << echo.stderr_text();
  const double sigma_deg = aligned->at("heading_std_rad").get<double>() / kRadPerDeg;
  EXPECT_LT(heading_error_deg(aligned->at("heading_deg").get<double>(), 75.0),
            std::max(3.0 * sigma_deg, 0.5));
  EXPECT_EQ(run.wait_for(20s).value_or(-1), 0) << run.stderr_text();
}

TEST_F(EndToEnd, SendStartNorthFindingInAnyCaseThenEchoShowsThePrompt) {
  // GIVEN run --method filter on a still simulated IMU at 10 x real time, and echo on Health
  const std::string id = test::unique_sensor_id("nf-send");
  const std::string domain = std::to_string(kNorthFindingDomain);
  test::ChildProcess echo(
      {kExe, "echo", "--topic", "Health", "--timeout", "120", "--domain", domain});
  test::ChildProcess run({kExe, "run", "--method", "filter", "--domain", domain, "--sensor-id", id,
                          "--source", "sim://?speed=10&duration=0&seed=4"});
  // WHEN the operator sends the command (kind and procedure in any case)
  const test::ProcessResult sent = test::run_process(
      {kExe, "send", "--kind", "Start_North_Finding", "--procedure", "TWO_POSITION", "--hold",
       "150", "--sensor-id", id, "--domain", domain, "--timeout", "30"});
  EXPECT_EQ(sent.exit_code, 0) << sent.err;
  // THEN Health carries the method and the first prompt (waits on echo's output)
  bool prompted = false;
  const auto until = std::chrono::steady_clock::now() + 90s;
  while (!prompted && std::chrono::steady_clock::now() < until && echo.running()) {
    std::istringstream lines(echo.stdout_text());
    for (std::string line; std::getline(lines, line);) {
      const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
      if (!j.is_object() || j.value("sensor_id", "") != id) continue;
      EXPECT_EQ(j.value("alignment_method", ""), "filter");
      const std::string prompt = j.value("north_finding", "");
      if (prompt.find("position 1 of 2") != std::string::npos) {
        prompted = true;
        EXPECT_EQ(j.value("commands_accepted", 0), 1);
        break;
      }
    }
    if (!prompted) std::this_thread::sleep_for(200ms);
  }
  run.send_signal(SIGTERM);
  echo.send_signal(SIGTERM);
  EXPECT_TRUE(prompted) << "run: " << run.stderr_text() << "\necho: " << echo.stderr_text();
  EXPECT_EQ(run.wait_for(20s).value_or(-1), 0) << run.stderr_text();
}

TEST_F(EndToEnd, SendRefusesABadNorthFindingProcedureOrHoldBeforeSending) {
  const test::ProcessResult procedure =
      test::run_process({kExe, "send", "--kind", "start_north_finding", "--procedure", "spin",
                         "--domain", std::to_string(kNorthFindingDomain), "--timeout", "1"});
  EXPECT_NE(procedure.exit_code, 0);
  EXPECT_NE(procedure.err.find("procedure = \"spin\": allowed two_position, four_position, maytag"),
            std::string::npos)
      << procedure.err;
  const test::ProcessResult hold =
      test::run_process({kExe, "send", "--kind", "start_north_finding", "--hold", "5", "--domain",
                         std::to_string(kNorthFindingDomain), "--timeout", "1"});
  EXPECT_NE(hold.exit_code, 0);
  EXPECT_NE(hold.err.find("hold_s = 5: out of range, allowed [10, 3600] s"), std::string::npos)
      << hold.err;
}

}  // namespace
}  // namespace gyrocompass
