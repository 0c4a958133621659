// The inputs side of the running component through real DDS, in-process: the Calibration topic
// (late joiners get it), Command and Position (validated, counted in Health, acted on), and a
// calibration campaign started by a Command on a simulated multi-pose IMU.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <numbers>
#include <set>
#include <string>
#include <thread>

#include "gyrocompass/component/calibration_record.hpp"
#include "gyrocompass/component/component.hpp"
#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/reader.hpp"
#include "gyrocompass/component/dds/topic.hpp"
#include "gyrocompass/component/dds/writer.hpp"
#include "gyrocompass/component/input_subscriber.hpp"
#include "gyrocompass/component/topic_qos.hpp"
#include "gyrocompass/component/topic_types.hpp"
#include "gyrocompass/estimator/alignment/heading_uncertainty.hpp"
#include "gyrocompass/estimator/earth_model.hpp"
#include "gyrocompass/hal/sim/sim_config.hpp"
#include "gyrocompass/hal/sim/sim_pose.hpp"
#include "gyrocompass/hal/sim/sim_source.hpp"
#include "gyrocompass/hal/standard_gravity.hpp"
#include "support/dds_test_config.hpp"
#include "support/running_component.hpp"

namespace gyrocompass::component {
namespace {

using namespace std::chrono_literals;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kRadSPerDegH = kDeg / 3600.0;
constexpr double kM_S2PerMg = hal::kStandardGravity_m_s2 * 1e-3;  // the unit mg

// Domain ids: tests/component/support/dds_domains.hpp (one list, distinct ids).
constexpr std::uint32_t kLateJoinerDomain = gyrocompass::test::domains::kInputsLateJoiner;
constexpr std::uint32_t kFileCalibrationDomain = gyrocompass::test::domains::kInputsFileCalibration;
constexpr std::uint32_t kInputsDomain = gyrocompass::test::domains::kInputs;
constexpr std::uint32_t kCampaignDomain = gyrocompass::test::domains::kInputsCampaign;
constexpr std::uint32_t kNorthFindingDomain = gyrocompass::test::domains::kInputsNorthFinding;

// The component on a thread and the static IMU at 49 deg N: support/running_component.hpp.
using test::RunningComponent;
using test::static_sim;

config::Config test_config(std::uint32_t domain, const std::string& sensor_id) {
  config::Config config;
  config.sensor_id = sensor_id;
  config.latitude_deg = 49.0;
  config.domain_id = domain;
  // These tests check triad's own behaviour (its predicted sigma, its window); the filter's
  // tests select it.
  config.alignment_method = estimator::AlignmentMethod::kTriad;
  return config;
}

/// Plain copies of what the tests look at (the samples' strings belong to the loan).
struct CalibrationSeen {
  std::array<double, 3> gyro_bias_rad_s{};
  std::array<double, 3> accel_bias_m_s2{};
  std::array<double, 3> gyro_bias_std_rad_s{};
  std::string method;
  std::uint32_t poses = 0;
  std::int64_t stamp_sec = 0;
};

struct HealthSeen {
  std::uint64_t commands_accepted = 0;
  std::uint64_t commands_rejected = 0;
  std::uint64_t positions_accepted = 0;
  std::uint64_t positions_rejected = 0;
  std::string last_input_rejection;
  double position_latitude_deg = 0.0;
  double position_height_m = 0.0;
  gyrocompass_CampaignState campaign_state = gyrocompass_CAMPAIGN_IDLE;
  std::uint32_t poses_collected = 0;
  std::uint32_t poses_required = 0;
  std::string campaign_prompt;
  std::string alignment_method;
  std::string north_finding;
  double north_finding_progress = 0.0;
};

/// A participant of the test with readers and writers of every topic involved.
struct Peer {
  explicit Peer(std::uint32_t domain)
      : participant(domain),
        calibration_topic(participant, kCalibrationTopic),
        health_topic(participant, kHealthTopic),
        heading_topic(participant, kHeadingTopic),
        command_topic(participant, kCommandTopic),
        position_topic(participant, kPositionTopic),
        calibration(participant, calibration_topic, status_reader_qos(16)),
        health(participant, health_topic, status_reader_qos(100000)),
        heading(participant, heading_topic, latest_value_reader_qos(100000)),
        command_writer(participant, command_topic, test::peer_writer_qos(16)),
        position_writer(participant, position_topic, test::peer_writer_qos(1)) {}

  /// Waits until both input writers matched the component's readers.
  bool inputs_matched(std::chrono::milliseconds timeout) const {
    return test::publications_matched({command_writer.handle(), position_writer.handle()}, timeout);
  }

  void send_command(const std::string& target, const char* kind, double lat = 0.0, double lon = 0.0,
                    double height = 0.0, std::uint32_t poses = 0) {
    gyrocompass_Command msg{};
    msg.sensor_id = const_cast<char*>(target.c_str());
    msg.kind = const_cast<char*>(kind);
    msg.command_seq = ++seq;
    msg.latitude_deg = lat;
    msg.longitude_deg = lon;
    msg.height_m = height;
    msg.poses = poses;
    msg.issuer = const_cast<char*>("test");
    ASSERT_GE(command_writer.write(msg), 0);
  }

  void send_north_finding(const std::string& target, const char* procedure, double hold_s) {
    gyrocompass_Command msg{};
    msg.sensor_id = const_cast<char*>(target.c_str());
    msg.kind = const_cast<char*>("start_north_finding");
    msg.command_seq = ++seq;
    msg.issuer = const_cast<char*>("test");
    msg.procedure = const_cast<char*>(procedure);
    msg.hold_s = hold_s;
    ASSERT_GE(command_writer.write(msg), 0);
  }

  void send_position(const std::string& target, double lat, double lon, double height) {
    gyrocompass_Position msg{};
    msg.sensor_id = const_cast<char*>(target.c_str());
    msg.latitude_deg = lat;
    msg.longitude_deg = lon;
    msg.height_m = height;
    msg.source = const_cast<char*>("gnss");
    ASSERT_GE(position_writer.write(msg), 0);
  }

  /// Takes Calibration samples of `id` until `until_ok` holds for one (or the timeout).
  std::optional<CalibrationSeen> calibration_where(
      const std::string& id, std::chrono::milliseconds timeout,
      const std::function<bool(const CalibrationSeen&)>& until_ok = {}) {
    std::optional<CalibrationSeen> found;
    test::take_until(calibration, timeout,
                     [&](const gyrocompass_Calibration& s, const dds_sample_info_t&) {
                       if (id != s.sensor_id) return false;
                       CalibrationSeen c;
                       for (std::size_t i = 0; i < 3; ++i) {
                         c.gyro_bias_rad_s[i] = s.gyro_bias_rad_s[i];
                         c.accel_bias_m_s2[i] = s.accel_bias_m_s2[i];
                         c.gyro_bias_std_rad_s[i] = s.gyro_bias_std_rad_s[i];
                       }
                       c.method = s.method;
                       c.poses = s.poses;
                       c.stamp_sec = s.stamp.sec;
                       if (until_ok && !until_ok(c)) return false;
                       found = c;
                       return true;
                     });
    return found;
  }

  /// Takes Health samples of `id` (all of them go to `seen`) until `until_ok` holds for one.
  bool health_until(const std::string& id, std::chrono::milliseconds timeout,
                    const std::function<bool(const HealthSeen&)>& until_ok,
                    HealthSeen* last = nullptr, std::set<std::string>* prompts = nullptr) {
    return test::take_until(health, timeout,
                            [&](const gyrocompass_Health& s, const dds_sample_info_t&) {
                              if (id != s.sensor_id) return false;
                              HealthSeen h{.commands_accepted = s.commands_accepted,
                                           .commands_rejected = s.commands_rejected,
                                           .positions_accepted = s.positions_accepted,
                                           .positions_rejected = s.positions_rejected,
                                           .last_input_rejection = s.last_input_rejection,
                                           .position_latitude_deg = s.position_latitude_deg,
                                           .position_height_m = s.position_height_m,
                                           .campaign_state = s.campaign_state,
                                           .poses_collected = s.poses_collected,
                                           .poses_required = s.poses_required,
                                           .campaign_prompt = s.campaign_prompt,
                                           .alignment_method = s.alignment_method,
                                           .north_finding = s.north_finding,
                                           .north_finding_progress = s.north_finding_progress};
                              if (prompts != nullptr) prompts->insert(h.campaign_prompt);
                              if (last != nullptr) *last = h;
                              return until_ok(h);
                            });
  }

  dds::Participant participant;
  dds::Topic<gyrocompass_Calibration> calibration_topic;
  dds::Topic<gyrocompass_Health> health_topic;
  dds::Topic<gyrocompass_Heading> heading_topic;
  dds::Topic<gyrocompass_Command> command_topic;
  dds::Topic<gyrocompass_Position> position_topic;
  dds::Reader<gyrocompass_Calibration> calibration;
  dds::Reader<gyrocompass_Health> health;
  dds::Reader<gyrocompass_Heading> heading;
  dds::Writer<gyrocompass_Command> command_writer;
  dds::Writer<gyrocompass_Position> position_writer;
  std::uint32_t seq = 0;
};

class InputsDds : public ::testing::Test {
 protected:
  void SetUp() override { test::use_loopback_dds_config(); }
};

TEST_F(InputsDds, GivenNoCalibrationFileThenALateJoinerGetsTheConfigBiases) {
  // GIVEN a running component with biases in its configuration
  const std::string id = test::unique_sensor_id("cal-late");
  config::Config config = test_config(kLateJoinerDomain, id);
  config.alignment.gyro_bias_rad_s = Eigen::Vector3d(1e-6, -2e-6, 3e-6);
  config.alignment.accel_bias_m_s2 = Eigen::Vector3d(0.01, -0.02, 0.03);
  RunningComponent running(config, static_sim(30.0, 1.0));
  // WHEN a reader joins a second later
  std::this_thread::sleep_for(1s);
  Peer late(kLateJoinerDomain);
  // THEN it gets the Calibration written at the start: the config biases, method "config"
  const auto c = late.calibration_where(id, 10s);
  ASSERT_TRUE(c.has_value()) << "no Calibration for a late joiner";
  EXPECT_EQ(c->method, "config");
  EXPECT_EQ(c->poses, 0U);
  EXPECT_EQ(c->gyro_bias_rad_s[0], 1e-6);
  EXPECT_EQ(c->gyro_bias_rad_s[1], -2e-6);
  EXPECT_EQ(c->gyro_bias_rad_s[2], 3e-6);
  EXPECT_EQ(c->accel_bias_m_s2[2], 0.03);
  EXPECT_EQ(c->gyro_bias_std_rad_s[0], 0.0);
  const auto now_s = std::chrono::duration_cast<std::chrono::seconds>(
                         std::chrono::system_clock::now().time_since_epoch())
                         .count();
  EXPECT_LE(std::abs(now_s - c->stamp_sec), 5);
}

TEST_F(InputsDds, GivenACalibrationRecordThenALateJoinerGetsItWithItsSigmasAndMethod) {
  const std::string id = test::unique_sensor_id("cal-file");
  CalibrationRecord record;
  record.gyro_bias_rad_s = Eigen::Vector3d(4.7e-6, -3.6e-6, 5.7e-6);
  record.gyro_bias_std_rad_s = Eigen::Vector3d(1e-7, 2e-7, 3e-7);
  record.accel_bias_m_s2 = Eigen::Vector3d(0.019, -0.0146, 0.0243);
  record.method = "multi-position joint";
  record.poses = 12;
  record.computed_wall_ns = 1714564800LL * 1000000000LL;  // 2024-05-01T12:00:00Z
  RunningComponent running(test_config(kFileCalibrationDomain, id), static_sim(30.0, 1.0),
                           [&](Component& c) { c.use_calibration(record); });
  std::this_thread::sleep_for(500ms);
  Peer late(kFileCalibrationDomain);
  const auto c = late.calibration_where(id, 10s);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->method, "multi-position joint");
  EXPECT_EQ(c->poses, 12U);
  EXPECT_EQ(c->gyro_bias_rad_s[0], 4.7e-6);
  EXPECT_EQ(c->gyro_bias_std_rad_s[2], 3e-7);
  EXPECT_EQ(c->accel_bias_m_s2[1], -0.0146);
  EXPECT_EQ(c->stamp_sec, 1714564800);
}

TEST_F(InputsDds, GivenCommandsAndPositionsThenValidOnesActAndBadOnesAreCountedAndLogged) {
  // GIVEN a component on a static simulated IMU at 49 deg N, in real time
  const std::string id = test::unique_sensor_id("inputs");
  Peer peer(kInputsDomain);
  RunningComponent running(test_config(kInputsDomain, id), static_sim(60.0, 1.0));
  ASSERT_TRUE(peer.inputs_matched(10s)) << "component's input readers not matched";

  // WHEN a valid position arrives (10 deg N, 100 m)
  peer.send_position(id, 10.0, 20.0, 100.0);
  // THEN Health counts it and reports it in use
  HealthSeen h;
  ASSERT_TRUE(peer.health_until(
      id, 10s, [](const HealthSeen& s) { return s.positions_accepted == 1; }, &h))
      << "positions_accepted " << h.positions_accepted;
  EXPECT_EQ(h.position_latitude_deg, 10.0);
  EXPECT_EQ(h.position_height_m, 100.0);
  EXPECT_EQ(h.positions_rejected, 0U);

  // AND the heading's sigma follows the new latitude and gravity: exactly the model's value at
  // 10 deg N, 100 m for the averaging time of the sample (GeographicLib gravity via EarthModel)
  const estimator::EarthModel earth10(10.0, 100.0);
  bool checked = false;
  const auto until = std::chrono::steady_clock::now() + 5s;
  while (!checked && std::chrono::steady_clock::now() < until) {
    if (!peer.heading.wait(200ms)) continue;
    peer.heading.take([&](const gyrocompass_Heading& s, const dds_sample_info_t&) {
      if (id != s.sensor_id || s.latitude_deg != 10.0 || s.averaging_time_s < 1.0) return;
      const estimator::AttitudeUncertainty u = estimator::predict_uncertainty(
          config::Config{}.alignment.noise, s.averaging_time_s, 10.0 * kDeg, earth10.gravity_m_s2(),
          earth10.earth_rate_rad_s());
      EXPECT_NEAR(s.heading_std_rad, u.heading_std_rad, 1e-12 * u.heading_std_rad);
      checked = true;
    });
  }
  EXPECT_TRUE(checked) << "no Heading at latitude 10 deg with an average";

  // WHEN bad inputs arrive: NaN latitude, height out of range, an unknown command, bad poses
  peer.send_position(id, std::nan(""), 20.0, 100.0);
  // KEEP_LAST 1 per instance: one at a time; the next only once this one was counted (a
  // condition, where a 300 ms sleep could be too short on a loaded machine)
  ASSERT_TRUE(peer.health_until(
      id, 10s, [](const HealthSeen& s) { return s.positions_rejected == 1; }, &h))
      << "positions_rejected " << h.positions_rejected;
  peer.send_position(id, 10.0, 20.0, 30000.0);
  peer.send_command(id, "self_destruct");
  peer.send_command(id, "start_calibration", 0.0, 0.0, 0.0, 3);
  peer.send_command(id, "set_position", 95.0, 0.0, 0.0);
  // and inputs for another gyrocompass, which are not ours to count
  peer.send_command("someone-else", "self_destruct");
  peer.send_position("someone-else", 1.0, 1.0, 1.0);
  // THEN each is rejected and counted, the position in use does not change, nothing crashes
  ASSERT_TRUE(peer.health_until(
      id, 10s,
      [](const HealthSeen& s) { return s.positions_rejected == 2 && s.commands_rejected == 3; },
      &h))
      << "rejected: positions " << h.positions_rejected << ", commands " << h.commands_rejected
      << "; last: " << h.last_input_rejection;
  EXPECT_EQ(h.positions_accepted, 1U);
  EXPECT_EQ(h.commands_accepted, 0U);
  EXPECT_EQ(h.position_latitude_deg, 10.0);
  // the last refusal handled: commands are taken before positions within one poll
  const std::set<std::string> last_candidates = {
      "Command rejected: set_position: latitude_deg = 95: out of range, allowed [-89, 89] deg",
      "Position rejected: height_m = 30000: out of range, allowed [-12000, 20000] m"};
  EXPECT_EQ(last_candidates.count(h.last_input_rejection), 1U) << h.last_input_rejection;

  // WHEN a valid set_position and a start_alignment command arrive
  peer.send_command(id, "set_position", -20.5, 30.0, -50.0);
  peer.send_command("*", "start_alignment");
  // THEN both are carried out
  ASSERT_TRUE(peer.health_until(
      id, 10s, [](const HealthSeen& s) { return s.commands_accepted == 2; }, &h))
      << "commands_accepted " << h.commands_accepted;
  EXPECT_EQ(h.position_latitude_deg, -20.5);
  EXPECT_EQ(h.position_height_m, -50.0);
  EXPECT_EQ(h.commands_rejected, 3U);
  running.join();
  EXPECT_EQ(running.summary().publish_errors, 0U);
  // the restart dropped the average: the final one is younger than the run
  EXPECT_LT(running.summary().solution.averaging_s,
            static_cast<double>(running.summary().samples_total) / 1000.0 - 0.5);
}

TEST_F(InputsDds, GivenStartCalibrationThenTheCampaignPromptsSolvesPublishesAndResumes) {
  // GIVEN a simulated IMU with ~1 deg/h and ~2 mg biases: a still start, the 12 calibration
  // poses (20 s holds, 3 s turns), then a pose to seek north in; played at 20x real time
  const std::string id = test::unique_sensor_id("campaign");
  hal::sim::SimConfig sim;
  sim.lat_deg = 49.0;
  sim.gyro_bias_deg_h = {1.0, -0.8, 1.2};
  sim.accel_bias_mg = {2.0, -1.5, 2.5};
  sim.seed = 11;
  sim.speed = hal::PlaybackSpeed{true, 20.0};
  sim.poses.push_back({.heading_deg = 30.0, .pitch_deg = 3.0, .roll_deg = -2.0, .hold_s = 40.0});
  for (const hal::sim::SimPose& p : hal::sim::calibration_poses_12(20.0, 3.0)) {
    sim.poses.push_back(p);
  }
  sim.poses.push_back({.heading_deg = 123.4,
                       .pitch_deg = 2.0,
                       .roll_deg = -3.0,
                       .hold_s = 45.0,
                       .transition_s = 3.0});
  Peer peer(kCampaignDomain);
  RunningComponent running(test_config(kCampaignDomain, id), sim);
  ASSERT_TRUE(peer.inputs_matched(5s));
  // the config's (zero) biases went out first
  const auto initial = peer.calibration_where(id, 5s);
  ASSERT_TRUE(initial.has_value());
  EXPECT_EQ(initial->method, "config");

  // WHEN the operator starts a campaign during the still start
  peer.send_command(id, "start_calibration", 0.0, 0.0, 0.0, 12);

  // THEN Health shows it collecting with prompts, and it ends solved with 12 poses
  HealthSeen h;
  std::set<std::string> prompts;
  ASSERT_TRUE(peer.health_until(
      id, 60s,
      [](const HealthSeen& s) {
        return s.campaign_state == gyrocompass_CAMPAIGN_SUCCEEDED ||
               s.campaign_state == gyrocompass_CAMPAIGN_FAILED;
      },
      &h, &prompts))
      << "campaign did not end; last prompt: " << h.campaign_prompt;
  ASSERT_EQ(h.campaign_state, gyrocompass_CAMPAIGN_SUCCEEDED) << h.campaign_prompt;
  EXPECT_EQ(h.poses_collected, 12U);
  EXPECT_EQ(h.poses_required, 12U);
  EXPECT_EQ(h.commands_accepted, 1U);
  bool told_hold = false;
  bool told_rotate = false;
  for (const std::string& p : prompts) {
    told_hold = told_hold || p.rfind("hold still", 0) == 0;
    told_rotate = told_rotate || p.rfind("rotate to a new orientation", 0) == 0;
  }
  EXPECT_TRUE(told_hold);
  EXPECT_TRUE(told_rotate);

  // AND the new Calibration is published: biases within 3 sigma of the simulated truth
  const auto solved = peer.calibration_where(
      id, 5s, [](const CalibrationSeen& c) { return c.method == "campaign joint"; });
  ASSERT_TRUE(solved.has_value());
  EXPECT_EQ(solved->poses, 12U);
  for (std::size_t i = 0; i < 3; ++i) {
    const double truth = sim.gyro_bias_deg_h[i] * kRadSPerDegH;
    EXPECT_GT(solved->gyro_bias_std_rad_s[i], 0.0);
    EXPECT_LT(std::abs(solved->gyro_bias_rad_s[i] - truth), 3.0 * solved->gyro_bias_std_rad_s[i])
        << "gyro axis " << i;
    EXPECT_NEAR(solved->accel_bias_m_s2[i], sim.accel_bias_mg[i] * kM_S2PerMg, 0.2 * kM_S2PerMg)
        << "accel axis " << i;
  }

  // AND north seeking resumes with it: the final pose aligns to the truth within 3 sigma
  ASSERT_TRUE(running.wait_end(60s));
  const estimator::AlignmentSolution& s = running.summary().solution;
  ASSERT_EQ(s.state, estimator::AlignmentState::kAligned) << s.fault_reason;
  const double error_rad =
      std::remainder(s.attitude.heading_rad - 123.4 * kDeg, 2.0 * std::numbers::pi);
  EXPECT_LT(std::abs(error_rad), 3.0 * s.uncertainty.heading_std_rad)
      << "heading " << s.attitude.heading_rad / kDeg << " deg, sigma "
      << s.uncertainty.heading_std_rad / kDeg << " deg";
}

TEST_F(InputsDds, GivenTriadThenStartNorthFindingIsRejectedWithTheReason) {
  const std::string id = test::unique_sensor_id("nf-triad");
  Peer peer(kNorthFindingDomain);
  RunningComponent running(test_config(kNorthFindingDomain, id), static_sim(60.0, 1.0));
  ASSERT_TRUE(peer.inputs_matched(10s));
  peer.send_north_finding(id, "two_position", 0.0);
  HealthSeen h;
  ASSERT_TRUE(peer.health_until(
      id, 20s, [](const HealthSeen& s) { return s.commands_rejected == 1; }, &h));
  EXPECT_EQ(h.alignment_method, "triad");
  EXPECT_EQ(h.last_input_rejection,
            "Command rejected: start_north_finding: needs alignment.method filter (the method in "
            "use is triad)");
  EXPECT_EQ(h.north_finding, "");
}

// Two-position north finding on a simulated IMU with a 1 deg/h bias per axis: still, a 180 deg
// turn at 150 s, still again, played at 10 x real time; holds of 20 s.
TEST_F(InputsDds, GivenTheFilterThenNorthFindingPromptsHoldTurnHoldDoneAndPublishesTheBiases) {
  const std::string id = test::unique_sensor_id("nf");
  config::Config config = test_config(kNorthFindingDomain, id);
  config.alignment_method = estimator::AlignmentMethod::kFilter;
  config.alignment.window_s = 10.0;
  config.filter.gyro_bias_prior_deg_h = 1.0;  // not calibrated
  hal::sim::SimConfig sim = static_sim(240.0, 10.0);
  sim.gyro_bias_deg_h = {1.0, 1.0, 1.0};
  sim.trajectory.maneuvers.push_back(
      hal::sim::Maneuver{.start_s = 150.0, .duration_s = 20.0, .heading_deg = 180.0});
  Peer peer(kNorthFindingDomain);
  RunningComponent running(config, sim);
  ASSERT_TRUE(peer.inputs_matched(20s));
  HealthSeen h;
  ASSERT_TRUE(peer.health_until(
      id, 20s, [](const HealthSeen&) { return true; }, &h));
  EXPECT_EQ(h.alignment_method, "filter");
  EXPECT_EQ(h.north_finding, "");

  peer.send_north_finding(id, "two_position", 20.0);
  // The prompts as phases: hold (position 1), turn, hold (position 2), done.
  std::vector<std::string> phases;
  const auto phase_of = [](const std::string& text) -> std::string {
    if (text.rfind("done", 0) == 0) return "done";
    if (text.rfind("turn", 0) == 0) return "turn";
    if (text.find("hold still") != std::string::npos) return "hold";
    return text;
  };
  double last_progress = 0.0;
  bool progress_monotonic = true;
  ASSERT_TRUE(peer.health_until(
      id, 120s,
      [&](const HealthSeen& s) {
        if (s.north_finding.empty()) return false;
        const std::string phase = phase_of(s.north_finding);
        if (phases.empty() || phases.back() != phase) phases.push_back(phase);
        if (s.north_finding_progress < last_progress) progress_monotonic = false;
        last_progress = s.north_finding_progress;
        return phase == "done";
      },
      &h))
      << "last prompt: " << h.north_finding;
  EXPECT_EQ(phases, (std::vector<std::string>{"hold", "turn", "hold", "done"}));
  EXPECT_TRUE(progress_monotonic);
  EXPECT_DOUBLE_EQ(h.north_finding_progress, 1.0);
  EXPECT_EQ(h.commands_accepted, 1U);

  const auto c = peer.calibration_where(
      id, 20s, [](const CalibrationSeen& seen) { return seen.method == "north-finding"; });
  ASSERT_TRUE(c.has_value()) << "no Calibration with method north-finding";
  EXPECT_EQ(c->poses, 2U);
  // The horizontal biases are observable after the turn: sigmas below the 1 deg/h prior, the
  // estimates within 3 sigma of the truth.
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_GT(c->gyro_bias_std_rad_s[i], 0.0);
    EXPECT_LT(c->gyro_bias_std_rad_s[i], 1.0 * kRadSPerDegH);
    EXPECT_NEAR(c->gyro_bias_rad_s[i], 1.0 * kRadSPerDegH, 3.0 * c->gyro_bias_std_rad_s[i]);
  }
}

}  // namespace
}  // namespace gyrocompass::component
