// AlignmentSolution -> Heading / Attitude / Health, HAL sample -> estimator measurement.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <string>
#include <tuple>

#include "gyrocompass/component/alignment_state.hpp"
#include "gyrocompass/component/attitude_message.hpp"
#include "gyrocompass/component/heading_message.hpp"
#include "gyrocompass/component/health_message.hpp"
#include "gyrocompass/component/imu_measurement.hpp"
#include "gyrocompass/estimator/alignment/triad.hpp"
#include "gyrocompass/runtime/imu_measurement.hpp"

namespace gyrocompass::component {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

estimator::AlignmentSolution aligned_solution(double roll_deg, double pitch_deg,
                                              double heading_deg) {
  estimator::AlignmentSolution s;
  s.state = estimator::AlignmentState::kAligned;
  s.t_ns = 30'000'000'000;
  s.attitude_valid = true;
  s.attitude.R_nb = estimator::rotation_from_euler(roll_deg * kRadPerDeg, pitch_deg * kRadPerDeg,
                                                   heading_deg * kRadPerDeg);
  s.attitude = estimator::attitude_from_rotation(s.attitude.R_nb);
  s.uncertainty.roll_std_rad = 2e-5;
  s.uncertainty.pitch_std_rad = 3e-5;
  s.uncertainty.heading_std_rad = 0.0133;
  // Distinct values in every cell so that a transposed or shuffled copy shows.
  s.uncertainty.covariance_rpy_rad2 << 4e-10, 1e-11, 2e-11,  //
      3e-11, 9e-10, 4e-11,                                   //
      5e-11, 6e-11, 1.77e-4;
  s.averaging_s = 30.0;
  s.progress = 1.0;
  s.samples = 30000;
  s.samples_total = 30500;
  s.invalid_samples = 7;
  s.motion_restarts = 1;
  return s;
}

const gyrocompass_Time kStamp{1700000000, 500};

// GIVEN attitudes over heading, tilt and sign combinations
class AttitudeConversion : public ::testing::TestWithParam<std::tuple<double, double, double>> {};

TEST_P(AttitudeConversion, QuaternionReproducesRnbAndYawIsHeading) {
  const auto [roll_deg, pitch_deg, heading_deg] = GetParam();
  const estimator::AlignmentSolution s = aligned_solution(roll_deg, pitch_deg, heading_deg);
  const std::string id = "imu-1";
  // WHEN converted
  const gyrocompass_Attitude att = make_attitude(s, id, kStamp);
  const gyrocompass_Heading hdg = make_heading(s, id, kStamp, 30.0, 49.0);
  // THEN the quaternion is a unit quaternion with w >= 0 whose rotation is R_nb
  const double norm = std::sqrt(att.q_nb_w * att.q_nb_w + att.q_nb_x * att.q_nb_x +
                                att.q_nb_y * att.q_nb_y + att.q_nb_z * att.q_nb_z);
  EXPECT_NEAR(norm, 1.0, 1e-12);
  EXPECT_GE(att.q_nb_w, 0.0);
  EXPECT_TRUE(rotation_nb(att).isApprox(s.attitude.R_nb, 1e-12)) << rotation_nb(att) << "\nvs\n"
                                                                 << s.attitude.R_nb;
  // and it rotates body vectors to NED: body x points along the heading when level
  const Eigen::Quaterniond q(att.q_nb_w, att.q_nb_x, att.q_nb_y, att.q_nb_z);
  const Eigen::Vector3d x_n = q * Eigen::Vector3d::UnitX();
  EXPECT_TRUE(x_n.isApprox(s.attitude.R_nb.col(0), 1e-12));
  // yaw == heading, Euler angles copied
  EXPECT_DOUBLE_EQ(att.yaw_rad, hdg.heading_rad);
  EXPECT_DOUBLE_EQ(att.yaw_rad, s.attitude.heading_rad);
  EXPECT_DOUBLE_EQ(att.roll_rad, s.attitude.roll_rad);
  EXPECT_DOUBLE_EQ(att.pitch_rad, s.attitude.pitch_rad);
  EXPECT_NEAR(hdg.heading_deg, std::fmod(heading_deg + 360.0, 360.0), 1e-9);
  // and the covariance is copied row-major
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      EXPECT_EQ(att.covariance_rpy_rad2[3 * row + col], s.uncertainty.covariance_rpy_rad2(row, col))
          << row << "," << col;
    }
  }
  EXPECT_EQ(att.state, gyrocompass_ALIGNED);
  EXPECT_EQ(att.stamp.sec, kStamp.sec);
  EXPECT_EQ(att.stamp.nanosec, kStamp.nanosec);
  EXPECT_EQ(std::string(att.sensor_id), id);
}

INSTANTIATE_TEST_SUITE_P(
    HeadingsAndTilts, AttitudeConversion,
    ::testing::Values(std::make_tuple(0.0, 0.0, 0.0), std::make_tuple(-3.0, 5.0, 123.4),
                      std::make_tuple(10.0, -20.0, 359.9), std::make_tuple(45.0, 60.0, 181.0),
                      std::make_tuple(-170.0, 1.0, 90.0), std::make_tuple(2.0, -89.0, 270.0)));

TEST(HeadingConversion, CopiesProgressAndSigma) {
  const estimator::AlignmentSolution s = aligned_solution(-3.0, 5.0, 123.4);
  const std::string id = "imu-1";
  const gyrocompass_Heading hdg = make_heading(s, id, kStamp, 30.0, 49.0);
  EXPECT_EQ(std::string(hdg.sensor_id), id);
  EXPECT_EQ(hdg.state, gyrocompass_ALIGNED);
  EXPECT_DOUBLE_EQ(hdg.heading_std_rad, 0.0133);
  EXPECT_DOUBLE_EQ(hdg.progress, 1.0);
  EXPECT_DOUBLE_EQ(hdg.averaging_time_s, 30.0);
  EXPECT_DOUBLE_EQ(hdg.window_s, 30.0);
  EXPECT_EQ(hdg.samples, 30000U);
  EXPECT_EQ(hdg.motion_restarts, 1U);
  EXPECT_DOUBLE_EQ(hdg.latitude_deg, 49.0);
  EXPECT_NEAR(hdg.heading_deg, 123.4, 1e-9);
}

TEST(HeadingConversion, WithoutEstimateSigmaIsPiAndCovarianceIsNotZero) {
  estimator::AlignmentSolution s;
  s.state = estimator::AlignmentState::kWaiting;
  const std::string id = "imu-1";
  const gyrocompass_Heading hdg = make_heading(s, id, kStamp, 30.0, 49.0);
  EXPECT_EQ(hdg.state, gyrocompass_WAITING);
  EXPECT_DOUBLE_EQ(hdg.heading_std_rad, std::numbers::pi);
  const gyrocompass_Attitude att = make_attitude(s, id, kStamp);
  EXPECT_DOUBLE_EQ(att.q_nb_w, 1.0);
  EXPECT_DOUBLE_EQ(att.covariance_rpy_rad2[0], std::numbers::pi * std::numbers::pi);
  EXPECT_DOUBLE_EQ(att.covariance_rpy_rad2[4], std::numbers::pi * std::numbers::pi);
  EXPECT_DOUBLE_EQ(att.covariance_rpy_rad2[8], std::numbers::pi * std::numbers::pi);
}

TEST(HeadingConversion, DegreesWrapIntoZeroTo360) {
  EXPECT_DOUBLE_EQ(heading_rad_to_deg(0.0), 0.0);
  EXPECT_NEAR(heading_rad_to_deg(std::numbers::pi), 180.0, 1e-12);
  EXPECT_NEAR(heading_rad_to_deg(-std::numbers::pi / 2), 270.0, 1e-12);
  const double almost_full = std::nextafter(2 * std::numbers::pi, 0.0);
  EXPECT_LT(heading_rad_to_deg(almost_full), 360.0);
  EXPECT_GE(heading_rad_to_deg(-1e-300), 0.0);
  EXPECT_LT(heading_rad_to_deg(-1e-300), 360.0);
}

TEST(StateConversion, EnumsMapOneToOneWithNames) {
  EXPECT_EQ(to_idl_state(estimator::AlignmentState::kWaiting), gyrocompass_WAITING);
  EXPECT_EQ(to_idl_state(estimator::AlignmentState::kCollecting), gyrocompass_COLLECTING);
  EXPECT_EQ(to_idl_state(estimator::AlignmentState::kAligned), gyrocompass_ALIGNED);
  EXPECT_EQ(to_idl_state(estimator::AlignmentState::kMotionDetected), gyrocompass_MOTION_DETECTED);
  EXPECT_EQ(to_idl_state(estimator::AlignmentState::kFault), gyrocompass_FAULT);
  // Same numeric values on both sides (documented in the IDL).
  EXPECT_EQ(static_cast<int>(estimator::AlignmentState::kMotionDetected),
            static_cast<int>(gyrocompass_MOTION_DETECTED));
  EXPECT_STREQ(state_name(gyrocompass_MOTION_DETECTED), "MOTION_DETECTED");
  EXPECT_STREQ(state_name(gyrocompass_ALIGNED), "ALIGNED");
  EXPECT_STREQ(source_state_name(gyrocompass_SOURCE_STALLED), "SOURCE_STALLED");
}

TEST(HealthConversion, CopiesEveryCounter) {
  const estimator::AlignmentSolution s = aligned_solution(0.0, 0.0, 10.0);
  hal::SourceHealth h;
  h.frames_ok = 11;
  h.crc_errors = 12;
  h.resyncs = 13;
  h.bytes_discarded = 14;
  h.sequence_gaps = 15;
  h.truncated_bytes = 16;
  h.parse_errors = 17;
  h.io_errors = 18;
  h.axis_invalid = {1, 2, 3, 4, 5, 6};
  h.measured_rate_hz = 962.41;
  h.rate_used_hz = 962.41;
  h.rate_implausible = true;
  h.arrival_jitter_s = 4.5e-4;
  h.timing_outliers = 19;
  h.sequence_gap_events = 20;
  h.over_temperature = true;
  h.over_temperature_limit_c = 70.0;
  h.over_temperature_frames = 21;
  h.device_state = hal::DeviceState::kReconnecting;
  h.disconnects = 22;
  h.reconnects = 23;
  h.reconnect_failures = 24;
  h.stalls = 25;
  h.can_error_frames = 26;
  h.can_dropped_messages = 27;
  h.can_ignored_frames = 28;
  h.can_last_error = "bus-off";
  h.bit.queried = true;
  h.bit.status.fill(0x7F);
  const std::string bit_summary = h.bit.summary();
  const std::string id = "imu-1";
  const std::string source = "kvh file x.kvh";
  const std::string error = "writing gyrocompass/Heading: Timeout";
  const gyrocompass_Health msg = make_health({.sensor_id = id,
                                              .stamp = kStamp,
                                              .source_description = source,
                                              .source = h,
                                              .solution = s,
                                              .source_state = gyrocompass_SOURCE_ENDED,
                                              .samples_total = 30500,
                                              .measured_rate_hz = 999.5,
                                              .nominal_rate_hz = 1000.0,
                                              .temperature_c = 40.0,
                                              .published_count = 600,
                                              .publish_errors = 2,
                                              .last_error = error,
                                              .bit_summary = bit_summary});
  EXPECT_EQ(std::string(msg.sensor_id), id);
  EXPECT_EQ(std::string(msg.source), source);
  EXPECT_EQ(std::string(msg.last_error), error);
  EXPECT_EQ(msg.state, gyrocompass_ALIGNED);
  EXPECT_EQ(msg.source_state, gyrocompass_SOURCE_ENDED);
  EXPECT_EQ(msg.frames_ok, 11U);
  EXPECT_EQ(msg.crc_errors, 12U);
  EXPECT_EQ(msg.resyncs, 13U);
  EXPECT_EQ(msg.bytes_discarded, 14U);
  EXPECT_EQ(msg.sequence_gaps, 15U);
  EXPECT_EQ(msg.truncated_bytes, 16U);
  EXPECT_EQ(msg.parse_errors, 17U);
  EXPECT_EQ(msg.io_errors, 18U);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(msg.axis_invalid[i], i + 1);
  EXPECT_EQ(msg.samples_invalid, 7U);
  EXPECT_EQ(msg.samples_total, 30500U);
  EXPECT_DOUBLE_EQ(msg.measured_rate_hz, 999.5);
  EXPECT_DOUBLE_EQ(msg.nominal_rate_hz, 1000.0);
  EXPECT_DOUBLE_EQ(msg.temperature_c, 40.0);
  EXPECT_EQ(msg.published_count, 600U);
  EXPECT_EQ(msg.publish_errors, 2U);
  // the device time line and link block
  EXPECT_DOUBLE_EQ(msg.device_rate_hz, 962.41);
  EXPECT_DOUBLE_EQ(msg.rate_used_hz, 962.41);
  EXPECT_TRUE(msg.rate_implausible);
  EXPECT_DOUBLE_EQ(msg.arrival_jitter_s, 4.5e-4);
  EXPECT_EQ(msg.timing_outliers, 19U);
  EXPECT_EQ(msg.sequence_gap_events, 20U);
  EXPECT_TRUE(msg.over_temperature);
  EXPECT_DOUBLE_EQ(msg.over_temperature_limit_c, 70.0);
  EXPECT_EQ(msg.over_temperature_frames, 21U);
  EXPECT_EQ(msg.device_state, gyrocompass_DEVICE_RECONNECTING);
  EXPECT_EQ(msg.disconnects, 22U);
  EXPECT_EQ(msg.reconnects, 23U);
  EXPECT_EQ(msg.reconnect_failures, 24U);
  EXPECT_EQ(msg.stalls, 25U);
  EXPECT_EQ(msg.can_error_frames, 26U);
  EXPECT_EQ(msg.can_dropped_messages, 27U);
  EXPECT_EQ(msg.can_ignored_frames, 28U);
  EXPECT_EQ(std::string(msg.can_last_error), "bus-off");
  EXPECT_TRUE(msg.bit_queried);
  EXPECT_TRUE(msg.bit_passed);
  EXPECT_EQ(std::string(msg.bit_summary), "pass");
}

TEST(HealthConversion, DeviceStatesMapOneToOne) {
  EXPECT_EQ(to_idl_device_state(hal::DeviceState::kNotApplicable),
            gyrocompass_DEVICE_NOT_APPLICABLE);
  EXPECT_EQ(to_idl_device_state(hal::DeviceState::kConnected), gyrocompass_DEVICE_CONNECTED);
  EXPECT_EQ(to_idl_device_state(hal::DeviceState::kStalled), gyrocompass_DEVICE_STALLED);
  EXPECT_EQ(to_idl_device_state(hal::DeviceState::kDisconnected), gyrocompass_DEVICE_DISCONNECTED);
  EXPECT_EQ(to_idl_device_state(hal::DeviceState::kReconnecting), gyrocompass_DEVICE_RECONNECTING);
}

TEST(ImuConversion, MeasurementKeepsTimeAxesAndValidity) {
  hal::ImuSample sample;
  sample.t_ns = 123'000'000;
  sample.gyro_rad_s = {1e-5, -2e-5, 3e-5};
  sample.accel_m_s2 = {0.1, -0.2, -7.5};
  sample.temperature_c = 41.0;
  sample.sequence = 99;
  const estimator::ImuMeasurement m = runtime::to_measurement(sample);
  EXPECT_EQ(m.t_ns, 123'000'000);
  EXPECT_EQ(m.gyro_rad_s, Eigen::Vector3d(1e-5, -2e-5, 3e-5));
  EXPECT_EQ(m.accel_m_s2, Eigen::Vector3d(0.1, -0.2, -7.5));
  EXPECT_TRUE(m.valid);
  sample.status = 0x73;  // accel z invalid
  EXPECT_FALSE(runtime::to_measurement(sample).valid);

  const std::string id = "imu-1";
  const gyrocompass_ImuSample raw = make_imu_sample(sample, id, kStamp);
  EXPECT_EQ(raw.t_device_ns, 123'000'000);
  EXPECT_DOUBLE_EQ(raw.gyro_rad_s[1], -2e-5);
  EXPECT_DOUBLE_EQ(raw.accel_m_s2[2], -7.5);
  EXPECT_EQ(raw.status, 0x73);
  EXPECT_EQ(raw.sequence, 99);
  EXPECT_DOUBLE_EQ(raw.temperature_c, 41.0);
}

}  // namespace
}  // namespace gyrocompass::component
