// The component's mapping of the aligner's solution onto NMEA fields, and the configuration of
// the output (component/src/nmea_output.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "gyrocompass/config/config.hpp"
#include "gyrocompass/estimator/alignment/triad.hpp"
#include "gyrocompass/estimator/earth_model.hpp"
#include "gyrocompass/runtime/nmea_output.hpp"
#include "nmea_parser.hpp"
#include "udp_receiver.hpp"

namespace gyrocompass::runtime {
namespace {

using estimator::AlignmentState;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

estimator::AlignmentSolution solution(AlignmentState state, bool attitude_valid) {
  estimator::AlignmentSolution s;
  s.state = state;
  s.attitude_valid = attitude_valid;
  s.attitude.heading_rad = 250.5 * kRadPerDeg;
  s.attitude.pitch_rad = -4.0 * kRadPerDeg;
  s.attitude.roll_rad = 7.25 * kRadPerDeg;
  s.uncertainty.heading_std_rad = 0.75 * kRadPerDeg;
  s.progress = 0.4;
  s.motion_restarts = 3;
  return s;
}

TEST(NmeaFix, GivenAlignedThenHeadingAttitudeAndSigmaInDegrees) {
  const nmea::Fix fix = to_nmea_fix(solution(AlignmentState::kAligned, true));
  EXPECT_TRUE(fix.aligned);
  EXPECT_TRUE(fix.attitude_valid);
  EXPECT_NEAR(fix.heading_deg, 250.5, 1e-9);
  EXPECT_NEAR(fix.pitch_deg, -4.0, 1e-9);
  EXPECT_NEAR(fix.roll_deg, 7.25, 1e-9);
  ASSERT_TRUE(fix.heading_std_deg);
  EXPECT_NEAR(*fix.heading_std_deg, 0.75, 1e-9);
  EXPECT_EQ(fix.state, "ALIGNED");
  EXPECT_EQ(fix.motion_restarts, 3U);
}

TEST(NmeaFix, GivenCollectingThenAttitudeButNoHeading) {
  const nmea::Fix fix = to_nmea_fix(solution(AlignmentState::kCollecting, true));
  EXPECT_FALSE(fix.aligned);
  EXPECT_TRUE(fix.attitude_valid);
  EXPECT_EQ(fix.state, "COLLECTING");
}

TEST(NmeaFix, GivenMotionOrFaultThenNothingValid) {
  for (const AlignmentState state :
       {AlignmentState::kMotionDetected, AlignmentState::kFault, AlignmentState::kWaiting}) {
    const nmea::Fix fix = to_nmea_fix(solution(state, true));
    EXPECT_FALSE(fix.aligned) << fix.state;
    EXPECT_FALSE(fix.attitude_valid) << fix.state;
    EXPECT_FALSE(fix.heading_std_deg) << fix.state;
  }
  EXPECT_EQ(to_nmea_fix(solution(AlignmentState::kMotionDetected, true)).state, "MOTION_DETECTED");
}

TEST(NmeaFix, GivenNavigatingThenHeadingValidAndThsSaysEstimated) {
  const nmea::Fix fix = to_nmea_fix(solution(AlignmentState::kNavigating, true));
  EXPECT_TRUE(fix.aligned);
  EXPECT_TRUE(fix.navigating);
  EXPECT_TRUE(fix.attitude_valid);
  EXPECT_EQ(fix.state, "NAVIGATING");
  EXPECT_EQ(nmea::ths_mode(fix.aligned, false, fix.navigating), nmea::ThsMode::kEstimated);
  EXPECT_EQ(nmea::ths_mode(true, false, false), nmea::ThsMode::kAutonomous);
}

TEST(NmeaFix, RateOfTurnIsTheHeadingRateWithTheEarthsRotationTakenOut) {
  // A tilted body turning about the vertical at psi' = 0.02 rad/s with constant pitch and
  // roll: its body rate from the Euler kinematics is (-sin(theta), sin(phi) cos(theta),
  // cos(phi) cos(theta)) psi', plus the earth rate seen in the body.
  const double roll = -20.0 * kRadPerDeg;
  const double pitch = 10.0 * kRadPerDeg;
  const double psi_dot_rad_s = 0.02;
  estimator::AlignmentSolution s = solution(AlignmentState::kNavigating, true);
  s.attitude.roll_rad = roll;
  s.attitude.pitch_rad = pitch;
  s.attitude.heading_rad = 30.0 * kRadPerDeg;
  s.attitude.R_nb = estimator::rotation_from_euler(roll, pitch, s.attitude.heading_rad);
  const Eigen::Vector3d omega_ie_n = estimator::EarthModel(49.0, 0.0).omega_ie_n_rad_s();
  const Eigen::Vector3d euler_rate_b(-std::sin(pitch), std::sin(roll) * std::cos(pitch),
                                     std::cos(roll) * std::cos(pitch));
  s.gyro_mean_rad_s = euler_rate_b * psi_dot_rad_s + s.attitude.R_nb.transpose() * omega_ie_n;
  const nmea::Fix fix = to_nmea_fix(s, omega_ie_n);
  ASSERT_TRUE(fix.rate_of_turn_deg_min);
  EXPECT_NEAR(*fix.rate_of_turn_deg_min, psi_dot_rad_s / kRadPerDeg * 60.0, 1e-9);
  // Without the earth rate taken out, a still body at 49 deg would turn by its vertical part.
  s.gyro_mean_rad_s = s.attitude.R_nb.transpose() * omega_ie_n;
  EXPECT_NEAR(*to_nmea_fix(s, omega_ie_n).rate_of_turn_deg_min, 0.0, 1e-9);
  EXPECT_FALSE(to_nmea_fix(solution(AlignmentState::kWaiting, false)).rate_of_turn_deg_min);
}

TEST(NmeaOutputConfig, GivenDisabledThenNoOutput) {
  EXPECT_EQ(make_nmea_output(config::NmeaConfig{}), nullptr);
}

TEST(NmeaOutputConfig, GivenUdpThenSentencesArriveAtTheDestination) {
  nmea::test::UdpReceiver rx;
  const config::NmeaConfig c{.enabled = true,
                             .destination = "udp://127.0.0.1:" + std::to_string(rx.port()),
                             .rate_hz = 2.0,
                             .when_not_aligned = config::NmeaNotAligned::kSilent};
  const auto out = make_nmea_output(c);
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(out->options().when_not_aligned, nmea::NotAligned::kSilent);
  out->emit(to_nmea_fix(solution(AlignmentState::kAligned, true)));
  const auto hdt = nmea::test::parse(rx.receive(2000).value_or(""));
  ASSERT_TRUE(hdt);
  EXPECT_EQ(hdt->address, "HEHDT");
  EXPECT_EQ(hdt->fields.at(0), "250.50");
}

TEST(NmeaOutputConfig, GivenABadDestinationThenAnErrorNamingItAndWhatIsAllowed) {
  const config::NmeaConfig c{.enabled = true, .destination = "tcp://host:1"};
  try {
    (void)make_nmea_output(c);
    FAIL() << "accepted tcp://";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'tcp://host:1'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("udp://HOST:PORT"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gyrocompass::runtime
