// Validation of the aiding inputs (Velocity, Depth) and their mapping to the estimator's time
// base: pure functions, no DDS.

#include "gyrocompass/component/aiding_validation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "gyrocompass/component/aiding_input.hpp"

namespace gyrocompass::component {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr gyrocompass_Time kStamp{.sec = 1766040000, .nanosec = 250000000};

gyrocompass_Velocity velocity(double vx, double vy, double vz, double sigma = 0.01) {
  gyrocompass_Velocity msg{};
  msg.sensor_id = const_cast<char*>("imu");
  msg.stamp = kStamp;
  msg.valid = true;
  msg.velocity_dvl_m_s[0] = vx;
  msg.velocity_dvl_m_s[1] = vy;
  msg.velocity_dvl_m_s[2] = vz;
  for (double& s : msg.sigma_m_s) s = sigma;
  msg.source = const_cast<char*>("dvl");
  return msg;
}

gyrocompass_Depth depth(double depth_m, double sigma_m = 0.05) {
  gyrocompass_Depth msg{};
  msg.sensor_id = const_cast<char*>("imu");
  msg.stamp = kStamp;
  msg.valid = true;
  msg.depth_m = depth_m;
  msg.sigma_m = sigma_m;
  msg.source = const_cast<char*>("pressure");
  return msg;
}

TEST(VelocityValidation, GivenAPingInRangeThenItIsAcceptedAsGiven) {
  gyrocompass_Velocity msg = velocity(1.5, -0.25, 0.05);
  msg.sigma_m_s[2] = 0.03;
  const auto v = validate_velocity(msg);
  ASSERT_TRUE(v.ok) << v.reason;
  EXPECT_TRUE(v.reason.empty());
  EXPECT_TRUE(v.value.valid);
  EXPECT_EQ(v.value.velocity_dvl_m_s, Eigen::Vector3d(1.5, -0.25, 0.05));
  EXPECT_EQ(v.value.sigma_m_s, Eigen::Vector3d(0.01, 0.01, 0.03));
  EXPECT_EQ(v.value.stamp_ns, 1766040000LL * 1000000000LL + 250000000LL);
  EXPECT_EQ(v.value.source, "dvl");
}

TEST(VelocityValidation, GivenTheLimitsThenTheyAreAccepted) {
  EXPECT_TRUE(validate_velocity(velocity(20.0, 0.0, 0.0, 5.0)).ok);
  EXPECT_TRUE(validate_velocity(velocity(0.0, -20.0, 0.0, 1e-6)).ok);
}

struct BadPing {
  gyrocompass_Velocity msg;
  const char* reason;  // the whole reason
};

class VelocityRejection : public ::testing::TestWithParam<BadPing> {};

TEST_P(VelocityRejection, GivenABadValueThenTheReasonNamesFieldValueAndRange) {
  const auto v = validate_velocity(GetParam().msg);
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.reason, GetParam().reason);
}

gyrocompass_Velocity with_sigma(double s0, double s1, double s2) {
  gyrocompass_Velocity msg = velocity(0.1, 0.2, 0.0);
  msg.sigma_m_s[0] = s0;
  msg.sigma_m_s[1] = s1;
  msg.sigma_m_s[2] = s2;
  return msg;
}

gyrocompass_Velocity with_stamp(std::int32_t sec, std::uint32_t nanosec) {
  gyrocompass_Velocity msg = velocity(0.1, 0.2, 0.0);
  msg.stamp = {.sec = sec, .nanosec = nanosec};
  return msg;
}

INSTANTIATE_TEST_SUITE_P(
    BadPings, VelocityRejection,
    ::testing::Values(
        BadPing{velocity(kNaN, 0.0, 0.0),
                "velocity_dvl_m_s[0] = nan: not a finite number, allowed [-20, 20] m/s"},
        BadPing{velocity(0.0, kInf, 0.0),
                "velocity_dvl_m_s[1] = inf: not a finite number, allowed [-20, 20] m/s"},
        BadPing{velocity(0.0, 0.0, -20.5),
                "velocity_dvl_m_s[2] = -20.5: out of range, allowed [-20, 20] m/s"},
        BadPing{velocity(15.0, 15.0, 0.0),
                "|velocity_dvl_m_s| = 21.213203435596427: out of range, allowed [0, 20] m/s"},
        BadPing{with_sigma(0.0, 0.01, 0.01), "sigma_m_s[0] = 0: out of range, allowed (0, 5] m/s"},
        BadPing{with_sigma(0.01, -0.01, 0.01),
                "sigma_m_s[1] = -0.01: out of range, allowed (0, 5] m/s"},
        BadPing{with_sigma(0.01, 0.01, 5.5),
                "sigma_m_s[2] = 5.5: out of range, allowed (0, 5] m/s"},
        BadPing{with_sigma(0.01, 0.01, kNaN),
                "sigma_m_s[2] = nan: not a finite number, allowed (0, 5] m/s"},
        BadPing{with_stamp(0, 0),
                "stamp = 0: not set, the time of the measurement is needed (UTC, the IMU's "
                "clock)"},
        BadPing{with_stamp(1766040000, 1000000000),
                "stamp.nanosec = 1000000000: out of range, allowed [0, 999999999] ns"}));

TEST(VelocityValidation, GivenNoBottomLockThenThePingPassesFlaggedInvalidWithItsValuesIgnored) {
  // A DVL without bottom lock often sends NaN or a sentinel: the flag decides, not the values.
  gyrocompass_Velocity msg = velocity(kNaN, -32.768, kInf, kNaN);
  msg.valid = false;
  const auto v = validate_velocity(msg);
  ASSERT_TRUE(v.ok) << v.reason;
  EXPECT_FALSE(v.value.valid);
  EXPECT_EQ(v.value.velocity_dvl_m_s, Eigen::Vector3d::Zero());
  EXPECT_EQ(v.value.sigma_m_s, Eigen::Vector3d::Zero());
  // but the stamp is still needed
  msg.stamp = {.sec = 0, .nanosec = 0};
  EXPECT_FALSE(validate_velocity(msg).ok);
}

TEST(VelocityValidation, GivenAHugeSourceNameThenOnlyItsFirst256CharactersAreKept) {
  const std::string huge(100000, 'x');
  gyrocompass_Velocity msg = velocity(0.0, 0.0, 0.0);
  msg.source = const_cast<char*>(huge.c_str());
  EXPECT_EQ(validate_velocity(msg).value.source.size(), 256U);
  msg.source = nullptr;
  EXPECT_EQ(validate_velocity(msg).value.source, "");
}

TEST(DepthValidation, GivenAReadingInRangeThenItIsAcceptedAsGiven) {
  const auto v = validate_depth(depth(1234.5, 0.4));
  ASSERT_TRUE(v.ok) << v.reason;
  EXPECT_TRUE(v.value.valid);
  EXPECT_EQ(v.value.depth_m, 1234.5);
  EXPECT_EQ(v.value.sigma_m, 0.4);
  EXPECT_EQ(v.value.source, "pressure");
  EXPECT_TRUE(validate_depth(depth(-100.0, 100.0)).ok);
  EXPECT_TRUE(validate_depth(depth(12000.0, 0.001)).ok);
}

TEST(DepthValidation, GivenABadValueThenTheReasonNamesFieldValueAndRange) {
  EXPECT_EQ(validate_depth(depth(12000.5)).reason,
            "depth_m = 12000.5: out of range, allowed [-100, 12000] m");
  EXPECT_EQ(validate_depth(depth(-101.0)).reason,
            "depth_m = -101: out of range, allowed [-100, 12000] m");
  EXPECT_EQ(validate_depth(depth(kNaN)).reason,
            "depth_m = nan: not a finite number, allowed [-100, 12000] m");
  EXPECT_EQ(validate_depth(depth(10.0, 0.0)).reason,
            "sigma_m = 0: out of range, allowed (0, 100] m");
  EXPECT_EQ(validate_depth(depth(10.0, 150.0)).reason,
            "sigma_m = 150: out of range, allowed (0, 100] m");
  EXPECT_EQ(validate_depth(depth(10.0, -kInf)).reason,
            "sigma_m = -inf: not a finite number, allowed (0, 100] m");
  gyrocompass_Depth unset = depth(10.0);
  unset.stamp = {.sec = 0, .nanosec = 0};
  EXPECT_EQ(validate_depth(unset).reason,
            "stamp = 0: not set, the time of the measurement is needed (UTC, the IMU's clock)");
  gyrocompass_Depth invalid = depth(kNaN, kNaN);
  invalid.valid = false;
  ASSERT_TRUE(validate_depth(invalid).ok);
  EXPECT_FALSE(validate_depth(invalid).value.valid);
}

TEST(AidingTime, GivenTheStampClockThenTheStampMapsToTheImuDeviceTime) {
  // GIVEN the first IMU sample (device time 5 ms) arrived at wall clock 1766040000.0 s
  runtime::StampClock clock;
  constexpr std::int64_t kFirstWallNs = 1766040000LL * 1000000000LL;
  clock.anchor(5'000'000, kFirstWallNs);
  // WHEN a ping stamped 2.25 s later arrives
  const auto ping = validate_velocity(velocity(0.5, 0.0, 0.0));
  ASSERT_TRUE(ping.ok);
  const estimator::VelocityMeasurement m = to_velocity_measurement(ping.value, clock);
  // THEN it is at device time 5 ms + 0.25 s, the time a Heading of that stamp would carry
  EXPECT_EQ(m.t_ns, 5'000'000 + 250'000'000);
  EXPECT_EQ(clock.host_ns(m.t_ns), ping.value.stamp_ns);
  EXPECT_EQ(m.velocity_d_m_s, Eigen::Vector3d(0.5, 0.0, 0.0));
  EXPECT_EQ(m.sigma_m_s, Eigen::Vector3d::Constant(0.01));
  EXPECT_TRUE(m.valid);
  const auto reading = validate_depth(depth(42.0, 0.2));
  const estimator::DepthMeasurement d = to_depth_measurement(reading.value, clock);
  EXPECT_EQ(d.t_ns, 255'000'000);
  EXPECT_EQ(d.depth_m, 42.0);
  EXPECT_EQ(d.sigma_m, 0.2);
  EXPECT_TRUE(d.valid);
}

}  // namespace
}  // namespace gyrocompass::component
