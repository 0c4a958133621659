// Health, ImuSample and Calibration through Fast DDS 2.9: `gyrocompass run` (Cyclone DDS) on a
// simulated static IMU with a calibration file and the raw ImuSample stream on, Fast DDS readers
// of the fastddsgen-generated types, and `gyrocompass echo` (Cyclone) on the same topics. Every
// field Fast DDS decodes is checked against the Cyclone decode of the same sample (paired by
// stamp or device time), and against independent truth: the calibration file written here, the
// simulator's configured rate, attitude, temperature and sample count, the earth rate and
// gravity. Domain 231 (tests/interop/CMakeLists.txt).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "fastdds_participant.hpp"
#include "fastdds_reader.hpp"
#include "gyrocompass/estimator/alignment/triad.hpp"
#include "gyrocompass/estimator/earth_model.hpp"
#include "gyrocompassPubSubTypes.h"
#include "interop_wait.hpp"
#include "support/child_process.hpp"
#include "support/dds_test_config.hpp"

namespace gyrocompass {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;
using Health = ::gyrocompass::Health;
using ImuSample = ::gyrocompass::ImuSample;
using Calibration = ::gyrocompass::Calibration;

const std::string kExe = GYROCOMPASS_EXE;
constexpr std::uint32_t kStatusDomain = 231;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// The simulation: static at heading 123.4, pitch 5, roll -3 deg, 49 deg N, 500 Hz, 30 s at 2x
// real time; its frames report 40 degC (SimConfig's default temperature) with every axis valid.
const std::string kSimSource =
    "sim://?heading=123.4&pitch=5&roll=-3&lat=49&seed=7&duration=30&rate=500&speed=2";
constexpr double kSimRateHz = 500.0;
constexpr std::uint64_t kSimSamples = 15000;  // 30 s at 500 Hz
constexpr double kSimTemperatureC = 40.0;
constexpr std::uint8_t kAllAxesValid = 0x77;  // KVH status: bits 0-2 gyro, 4-6 accel valid
// publish.imu_rate_hz=50 (run argument below): every 10th sample, 20 ms apart
constexpr std::int64_t kImuPeriodNs = 20'000'000;

// The calibration file of this test (docs/calibration.md), and its values as the truth.
constexpr const char* kCalibrationYaml = R"(calibration:
  method: "fastdds interop bench"
  created_utc: "2025-03-04T05:06:07Z"
  poses: 9
  gyro_bias_rad_s: [1.5e-06, -2.5e-06, 3.5e-06]
  gyro_bias_std_rad_s: [1e-07, 2e-07, 3e-07]
  accel_bias_m_s2: [0.011, -0.012, 0.013]
  accel_bias_std_m_s2: [4e-05, 5e-05, 6e-05]
)";
constexpr std::int32_t kCalibrationStampSec = 1741064767;  // 2025-03-04T05:06:07Z
constexpr double kGyroBias[3] = {1.5e-06, -2.5e-06, 3.5e-06};
constexpr double kGyroBiasStd[3] = {1e-07, 2e-07, 3e-07};
constexpr double kAccelBias[3] = {0.011, -0.012, 0.013};
constexpr double kAccelBiasStd[3] = {4e-05, 5e-05, 6e-05};

// The IDL enumerators, in declaration order (the values Fast DDS decodes).
const char* const kAlignmentStates[] = {"WAITING", "COLLECTING", "ALIGNED", "MOTION_DETECTED",
                                        "FAULT"};
const char* const kSourceStates[] = {"SOURCE_OK", "SOURCE_STALLED", "SOURCE_ERROR", "SOURCE_ENDED"};
const char* const kDeviceStates[] = {"DEVICE_NOT_APPLICABLE", "DEVICE_CONNECTED", "DEVICE_STALLED",
                                     "DEVICE_DISCONNECTED", "DEVICE_RECONNECTING"};
const char* const kCampaignStates[] = {"CAMPAIGN_IDLE", "CAMPAIGN_COLLECTING", "CAMPAIGN_SUCCEEDED",
                                       "CAMPAIGN_FAILED"};

/// The JSON lines `gyrocompass echo` printed for our sensor_id.
std::vector<json> echo_lines(const std::string& text, const std::string& id) {
  std::vector<json> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    json j = json::parse(line);
    if (j.at("sensor_id") == id) out.push_back(std::move(j));
  }
  return out;
}

void expect_field(const json& j, const char* name, double fastdds) {
  if (std::isnan(fastdds)) {
    EXPECT_TRUE(j.at(name).is_null()) << name;  // JSON has no NaN: echo prints null
  } else {
    EXPECT_EQ(j.at(name).get<double>(), fastdds) << name;
  }
}
template <typename T>
void expect_field(const json& j, const char* name, const T& fastdds) {
  EXPECT_EQ(j.at(name).get<T>(), fastdds) << name;
}
template <typename T, std::size_t N>
void expect_field(const json& j, const char* name, const std::array<T, N>& fastdds) {
  ASSERT_EQ(j.at(name).size(), N) << name;
  for (std::size_t i = 0; i < N; ++i) EXPECT_EQ(j.at(name)[i].get<T>(), fastdds[i]) << name;
}
template <std::size_t N>
void expect_enum(const json& j, const char* name, const char* const (&names)[N], unsigned value) {
  ASSERT_LT(value, N) << name;
  EXPECT_EQ(j.at(name).get<std::string>(), names[value]) << name;
}

#define EXPECT_FIELD(j, sample, name) expect_field(j, #name, sample.name())

/// Every Health field decoded by Fast DDS equals the Cyclone decode.
void expect_same_health(const Health& h, const json& j) {
  EXPECT_FIELD(j, h, sensor_id);
  EXPECT_EQ(j.at("stamp").at("sec").get<std::int32_t>(), h.stamp().sec());
  EXPECT_EQ(j.at("stamp").at("nanosec").get<std::uint32_t>(), h.stamp().nanosec());
  EXPECT_FIELD(j, h, source);
  expect_enum(j, "state", kAlignmentStates, h.state());
  expect_enum(j, "source_state", kSourceStates, h.source_state());
  EXPECT_FIELD(j, h, frames_ok);
  EXPECT_FIELD(j, h, crc_errors);
  EXPECT_FIELD(j, h, resyncs);
  EXPECT_FIELD(j, h, bytes_discarded);
  EXPECT_FIELD(j, h, sequence_gaps);
  EXPECT_FIELD(j, h, truncated_bytes);
  EXPECT_FIELD(j, h, parse_errors);
  EXPECT_FIELD(j, h, io_errors);
  EXPECT_FIELD(j, h, axis_invalid);
  EXPECT_FIELD(j, h, samples_invalid);
  EXPECT_FIELD(j, h, samples_total);
  EXPECT_FIELD(j, h, measured_rate_hz);
  EXPECT_FIELD(j, h, nominal_rate_hz);
  EXPECT_FIELD(j, h, temperature_c);
  EXPECT_FIELD(j, h, published_count);
  EXPECT_FIELD(j, h, publish_errors);
  EXPECT_FIELD(j, h, last_error);
  EXPECT_FIELD(j, h, device_rate_hz);
  EXPECT_FIELD(j, h, rate_used_hz);
  EXPECT_FIELD(j, h, rate_implausible);
  EXPECT_FIELD(j, h, arrival_jitter_s);
  EXPECT_FIELD(j, h, timing_outliers);
  EXPECT_FIELD(j, h, sequence_gap_events);
  EXPECT_FIELD(j, h, over_temperature);
  EXPECT_FIELD(j, h, over_temperature_limit_c);
  EXPECT_FIELD(j, h, over_temperature_frames);
  expect_enum(j, "device_state", kDeviceStates, h.device_state());
  EXPECT_FIELD(j, h, disconnects);
  EXPECT_FIELD(j, h, reconnects);
  EXPECT_FIELD(j, h, reconnect_failures);
  EXPECT_FIELD(j, h, stalls);
  EXPECT_FIELD(j, h, can_error_frames);
  EXPECT_FIELD(j, h, can_dropped_messages);
  EXPECT_FIELD(j, h, can_ignored_frames);
  EXPECT_FIELD(j, h, can_last_error);
  EXPECT_FIELD(j, h, bit_queried);
  EXPECT_FIELD(j, h, bit_passed);
  EXPECT_FIELD(j, h, bit_summary);
  EXPECT_FIELD(j, h, heading_readers);
  EXPECT_FIELD(j, h, attitude_readers);
  EXPECT_FIELD(j, h, health_readers);
  EXPECT_FIELD(j, h, reader_matches);
  EXPECT_FIELD(j, h, incompatible_qos_readers);
  EXPECT_FIELD(j, h, last_incompatible_policy);
  EXPECT_FIELD(j, h, deadlines_missed);
  EXPECT_FIELD(j, h, liveliness_lost);
  EXPECT_FIELD(j, h, commands_accepted);
  EXPECT_FIELD(j, h, commands_rejected);
  EXPECT_FIELD(j, h, positions_accepted);
  EXPECT_FIELD(j, h, positions_rejected);
  EXPECT_FIELD(j, h, last_input_rejection);
  EXPECT_FIELD(j, h, position_latitude_deg);
  EXPECT_FIELD(j, h, position_height_m);
  expect_enum(j, "campaign_state", kCampaignStates, h.campaign_state());
  EXPECT_FIELD(j, h, poses_collected);
  EXPECT_FIELD(j, h, poses_required);
  EXPECT_FIELD(j, h, campaign_prompt);
  EXPECT_FIELD(j, h, alignment_method);
  EXPECT_FIELD(j, h, north_finding);
  EXPECT_FIELD(j, h, north_finding_progress);
  EXPECT_FIELD(j, h, velocities_accepted);
  EXPECT_FIELD(j, h, velocities_rejected);
  EXPECT_FIELD(j, h, velocities_used);
  EXPECT_FIELD(j, h, velocities_gated);
  EXPECT_FIELD(j, h, velocities_invalid);
  EXPECT_FIELD(j, h, velocities_stale);
  EXPECT_FIELD(j, h, depths_accepted);
  EXPECT_FIELD(j, h, depths_rejected);
  EXPECT_FIELD(j, h, depths_used);
  EXPECT_FIELD(j, h, depths_gated);
  EXPECT_FIELD(j, h, depths_invalid);
  EXPECT_FIELD(j, h, depths_stale);
}

void expect_same_imu_sample(const ImuSample& s, const json& j) {
  EXPECT_EQ(j.at("stamp").at("sec").get<std::int32_t>(), s.stamp().sec());
  EXPECT_EQ(j.at("stamp").at("nanosec").get<std::uint32_t>(), s.stamp().nanosec());
  EXPECT_FIELD(j, s, t_device_ns);
  EXPECT_FIELD(j, s, gyro_rad_s);
  EXPECT_FIELD(j, s, accel_m_s2);
  EXPECT_FIELD(j, s, temperature_c);
  EXPECT_EQ(j.at("status").get<unsigned>(), s.status());
  EXPECT_EQ(j.at("sequence").get<unsigned>(), s.sequence());
}

void expect_same_calibration(const Calibration& c, const json& j) {
  EXPECT_EQ(j.at("stamp").at("sec").get<std::int32_t>(), c.stamp().sec());
  EXPECT_EQ(j.at("stamp").at("nanosec").get<std::uint32_t>(), c.stamp().nanosec());
  EXPECT_FIELD(j, c, gyro_bias_rad_s);
  EXPECT_FIELD(j, c, accel_bias_m_s2);
  EXPECT_FIELD(j, c, gyro_bias_std_rad_s);
  EXPECT_FIELD(j, c, accel_bias_std_m_s2);
  EXPECT_FIELD(j, c, method);
  EXPECT_FIELD(j, c, poses);
}

/// `gyrocompass echo --topic T` on our domain, stopped with SIGINT; returns its output.
std::string stop_echo(test::ChildProcess& echo) {
  echo.send_signal(SIGINT);
  const std::optional<int> code = echo.wait_for(30s);
  EXPECT_TRUE(code.has_value()) << "gyrocompass echo did not stop on SIGINT";
  EXPECT_EQ(code.value_or(-1), 0) << echo.stderr_text();
  return echo.stdout_text();
}

class FastDdsStatusTopics : public ::testing::Test {
 protected:
  void SetUp() override { test::use_loopback_dds_config(); }
};

TEST_F(FastDdsStatusTopics, HealthImuSampleAndCalibrationDecodeFieldByFieldAsCycloneDoes) {
  const std::filesystem::path dir = test::make_temp_dir("fastdds-status");
  const std::filesystem::path calibration_file = dir / "imu-bench.yaml";
  std::ofstream(calibration_file) << kCalibrationYaml;
  const std::string id = test::unique_sensor_id("fastdds-status");
  const std::string domain = std::to_string(kStatusDomain);

  // GIVEN Fast DDS readers as a topside tool would make them: Health and Calibration RELIABLE
  // TRANSIENT_LOCAL, ImuSample BEST_EFFORT in partition "onboard", and a Heading reader
  test::FastDdsParticipant participant(kStatusDomain);
  test::FastDdsReader<::gyrocompass::HealthPubSubType> health_reader(
      participant, "gyrocompass/Health", test::ReaderQos::reliable_transient_local(1000));
  test::FastDdsReader<::gyrocompass::CalibrationPubSubType> calibration_reader(
      participant, "gyrocompass/Calibration", test::ReaderQos::reliable_transient_local(16));
  test::FastDdsReader<::gyrocompass::ImuSamplePubSubType> imu_reader(
      participant, "gyrocompass/ImuSample", test::ReaderQos::best_effort(2000, "onboard"));
  test::FastDdsReader<::gyrocompass::HeadingPubSubType> heading_reader(participant,
                                                                       "gyrocompass/Heading");
  EXPECT_EQ(health_reader.type_name(), "gyrocompass::Health");
  EXPECT_EQ(imu_reader.type_name(), "gyrocompass::ImuSample");
  EXPECT_EQ(calibration_reader.type_name(), "gyrocompass::Calibration");
  // and Cyclone readers of the same topics (gyrocompass echo)
  test::ChildProcess echo_health({kExe, "echo", "--topic", "Health", "--domain", domain});
  test::ChildProcess echo_imu({kExe, "echo", "--topic", "ImuSample", "--domain", domain});
  test::ChildProcess echo_calibration({kExe, "echo", "--topic", "Calibration", "--domain", domain});

  // WHEN gyrocompass runs with the calibration file and ImuSample at 50 Hz
  std::vector<Health> healths;
  std::vector<Calibration> calibrations;
  std::vector<ImuSample> imus;
  std::vector<::gyrocompass::Heading> headings;
  auto drain = [&] {
    imu_reader.drain(imus, 50ms);
    health_reader.drain(healths, 0ms);
    calibration_reader.drain(calibrations, 0ms);
    heading_reader.drain(headings, 0ms);
  };
  test::ChildProcess run({kExe, "run", "--method", "triad", "--source", kSimSource, "--domain",
                          domain, "--sensor-id", id, "--lat", "49", "--window", "10",
                          "--calibration", calibration_file.string(), "--set",
                          "publish.imu_rate_hz=50"});
  const auto until = std::chrono::steady_clock::now() + 120s;
  while (run.running() && std::chrono::steady_clock::now() < until) drain();
  const std::optional<int> code = run.wait_for(10s);
  ASSERT_TRUE(code.has_value()) << "gyrocompass run did not end within 120 s";
  EXPECT_EQ(*code, 0) << run.stderr_text();
  for (int i = 0; i < 20; ++i) drain();  // what is still in flight
  const std::vector<json> cyclone_health = echo_lines(stop_echo(echo_health), id);
  const std::vector<json> cyclone_imu = echo_lines(stop_echo(echo_imu), id);
  const std::vector<json> cyclone_calibration = echo_lines(stop_echo(echo_calibration), id);
  std::erase_if(healths, [&](const Health& h) { return h.sensor_id() != id; });
  std::erase_if(calibrations, [&](const Calibration& c) { return c.sensor_id() != id; });
  std::erase_if(imus, [&](const ImuSample& s) { return s.sensor_id() != id; });
  ASSERT_FALSE(healths.empty()) << run.stderr_text();
  ASSERT_FALSE(calibrations.empty()) << run.stderr_text();
  ASSERT_GE(imus.size(), 100U) << run.stderr_text();

  // THEN the Calibration is the file's, and Cyclone decoded the same
  const Calibration& cal = calibrations.back();
  EXPECT_EQ(cal.stamp().sec(), kCalibrationStampSec);
  EXPECT_EQ(cal.stamp().nanosec(), 0U);
  EXPECT_EQ(cal.method(), "fastdds interop bench");
  EXPECT_EQ(cal.poses(), 9U);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(cal.gyro_bias_rad_s()[i], kGyroBias[i]) << i;
    EXPECT_EQ(cal.gyro_bias_std_rad_s()[i], kGyroBiasStd[i]) << i;
    EXPECT_EQ(cal.accel_bias_m_s2()[i], kAccelBias[i]) << i;
    EXPECT_EQ(cal.accel_bias_std_m_s2()[i], kAccelBiasStd[i]) << i;
  }
  ASSERT_FALSE(cyclone_calibration.empty());
  expect_same_calibration(cal, cyclone_calibration.back());

  // AND every Health report both decoded is equal field by field
  std::map<std::int64_t, const json*> cyclone_health_by_stamp;
  for (const json& j : cyclone_health) {
    const std::int64_t t_ns = test::stamp_ns(j.at("stamp").at("sec").get<std::int32_t>(),
                                             j.at("stamp").at("nanosec").get<std::uint32_t>());
    cyclone_health_by_stamp[t_ns] = &j;
  }
  std::size_t health_pairs = 0;
  for (const Health& h : healths) {
    const auto it =
        cyclone_health_by_stamp.find(test::stamp_ns(h.stamp().sec(), h.stamp().nanosec()));
    if (it == cyclone_health_by_stamp.end()) continue;
    ++health_pairs;
    SCOPED_TRACE("Health #" + std::to_string(health_pairs));
    expect_same_health(h, *it->second);
  }
  EXPECT_GE(health_pairs, 5U) << healths.size() << " Fast DDS, " << cyclone_health.size()
                              << " Cyclone";
  // AND the final report is the simulation's truth
  const Health& last = healths.back();
  EXPECT_EQ(last.source_state(), ::gyrocompass::SOURCE_ENDED);
  EXPECT_EQ(last.state(), ::gyrocompass::ALIGNED);
  EXPECT_NE(last.source().find("heading 123.4 deg, pitch 5 deg, roll -3 deg"), std::string::npos)
      << last.source();
  EXPECT_EQ(last.samples_total(), kSimSamples);
  EXPECT_EQ(last.frames_ok(), kSimSamples);
  EXPECT_EQ(last.crc_errors(), 0U);
  EXPECT_EQ(last.sequence_gaps(), 0U);
  EXPECT_EQ(last.samples_invalid(), 0U);
  EXPECT_EQ(last.nominal_rate_hz(), kSimRateHz);
  EXPECT_EQ(last.temperature_c(), kSimTemperatureC);
  EXPECT_EQ(last.device_state(), ::gyrocompass::DEVICE_NOT_APPLICABLE);
  EXPECT_EQ(last.position_latitude_deg(), 49.0);
  EXPECT_EQ(last.position_height_m(), 0.0);
  EXPECT_EQ(last.alignment_method(), "triad");
  EXPECT_EQ(last.campaign_state(), ::gyrocompass::CAMPAIGN_IDLE);
  EXPECT_EQ(last.publish_errors(), 0U);
  EXPECT_EQ(last.last_error(), "");
  EXPECT_GE(last.heading_readers(), 1U);  // the Fast DDS Heading reader
  EXPECT_GE(last.health_readers(), 2U);   // Fast DDS and gyrocompass echo
  EXPECT_EQ(last.commands_accepted() + last.commands_rejected(), 0U);
  EXPECT_GT(last.published_count(), kSimSamples / 10);  // ImuSample alone: every 10th sample

  // AND every ImuSample both decoded is equal field by field
  std::map<std::int64_t, const json*> cyclone_imu_by_t;
  for (const json& j : cyclone_imu) cyclone_imu_by_t[j.at("t_device_ns").get<std::int64_t>()] = &j;
  std::size_t imu_pairs = 0;
  for (const ImuSample& s : imus) {
    const auto it = cyclone_imu_by_t.find(s.t_device_ns());
    if (it == cyclone_imu_by_t.end()) continue;
    ++imu_pairs;
    SCOPED_TRACE("ImuSample t_device_ns " + std::to_string(s.t_device_ns()));
    expect_same_imu_sample(s, *it->second);
  }
  EXPECT_GE(imu_pairs, 100U) << imus.size() << " Fast DDS, " << cyclone_imu.size() << " Cyclone";
  // AND the samples are the simulation's: every 10th 500 Hz frame (the sequence counter, 0..127,
  // advances by the frames between two samples), all axes valid, 40 degC, stamped on one
  // device-time line
  const ImuSample& first = imus.front();
  const std::int64_t stamp_minus_t_ns =
      test::stamp_ns(first.stamp().sec(), first.stamp().nanosec()) - first.t_device_ns();
  Eigen::Vector3d gyro_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_sum = Eigen::Vector3d::Zero();
  for (const ImuSample& s : imus) {
    EXPECT_EQ(s.status(), kAllAxesValid);
    EXPECT_EQ(s.temperature_c(), kSimTemperatureC);
    const std::int64_t dt_ns = s.t_device_ns() - first.t_device_ns();
    const std::int64_t frames = std::llround(static_cast<double>(dt_ns) / 2e6);  // 500 Hz
    EXPECT_EQ(frames % (kImuPeriodNs / 2'000'000), 0) << s.t_device_ns();
    EXPECT_NEAR(static_cast<double>(dt_ns), static_cast<double>(frames) * 2e6,
                1e-4 * static_cast<double>(dt_ns) + 1e3)
        << s.t_device_ns();
    EXPECT_EQ(static_cast<int>(s.sequence()), static_cast<int>((first.sequence() + frames) % 128))
        << s.t_device_ns();
    EXPECT_NEAR(static_cast<double>(test::stamp_ns(s.stamp().sec(), s.stamp().nanosec()) -
                                    s.t_device_ns() - stamp_minus_t_ns),
                0.0, 1.0);
    gyro_sum += Eigen::Vector3d(s.gyro_rad_s()[0], s.gyro_rad_s()[1], s.gyro_rad_s()[2]);
    accel_sum += Eigen::Vector3d(s.accel_m_s2()[0], s.accel_m_s2()[1], s.accel_m_s2()[2]);
  }
  // and their means are the earth rate and the specific force of the simulated attitude (raw:
  // ImuSample carries no bias correction). White noise of one 500 Hz sample: ARW 0.012 deg/sqrt(h)
  // -> 7.8e-5 rad/s, 0.12 mg/sqrt(Hz) -> 2.6e-2 m/s^2; the mean of n checked to 5 sigma.
  const double n = static_cast<double>(imus.size());
  const Eigen::Matrix3d R_nb =
      estimator::rotation_from_euler(-3.0 * kRadPerDeg, 5.0 * kRadPerDeg, 123.4 * kRadPerDeg);
  const estimator::EarthModel earth(49.0, 0.0);
  const Eigen::Vector3d omega_b = R_nb.transpose() * earth.omega_ie_n_rad_s();
  const Eigen::Vector3d f_b = R_nb.transpose() * -earth.gravity_n_m_s2();
  EXPECT_LT((gyro_sum / n - omega_b).norm(), 5.0 * 7.8e-5 * std::sqrt(3.0 / n))
      << (gyro_sum / n).transpose() << " vs " << omega_b.transpose();
  EXPECT_LT((accel_sum / n - f_b).norm(), 5.0 * 2.6e-2 * std::sqrt(3.0 / n))
      << (accel_sum / n).transpose() << " vs " << f_b.transpose();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gyrocompass
