// Multi-pose simulation (calibration campaigns): schedule lengths, hold truth, transitions
// that integrate to the next pose, the sample source equal to the byte path, pose-list parsing.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <GeographicLib/Constants.hpp>
#include <GeographicLib/NormalGravity.hpp>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "calibration_support.hpp"
#include "gyrocompass/hal/sim/pose_schedule.hpp"
#include "gyrocompass/hal/sim/sim_pose.hpp"
#include "gyrocompass/hal/sim/sim_source.hpp"
#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::hal::sim {
namespace {

using caltest::kDeg;
using std::chrono::milliseconds;

constexpr double kFloatRelative = 1.2e-7;

/// Truth computed here: Euler -> rotation by explicit elementary rotations, earth rate and
/// gravity from GeographicLib.
struct Earth {
  Eigen::Vector3d omega_n;
  Eigen::Vector3d g_n;
};
Earth earth_at(double lat_deg) {
  const double omega = GeographicLib::Constants::WGS84_omega<double>();
  double gy = 0.0;
  double gz = 0.0;
  (void)GeographicLib::NormalGravity::WGS84().Gravity(lat_deg, 0.0, gy, gz);
  return {omega * Eigen::Vector3d(std::cos(lat_deg * kDeg), 0.0, -std::sin(lat_deg * kDeg)),
          Eigen::Vector3d(gy, 0.0, -gz)};
}
Eigen::Matrix3d euler(const SimPose& p) {
  const auto rz = [](double a) {
    Eigen::Matrix3d r;
    r << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
    return r;
  };
  const auto ry = [](double a) {
    Eigen::Matrix3d r;
    r << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
    return r;
  };
  const auto rx = [](double a) {
    Eigen::Matrix3d r;
    r << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
    return r;
  };
  return rz(p.heading_deg * kDeg) * ry(p.pitch_deg * kDeg) * rx(p.roll_deg * kDeg);
}

std::vector<ImuSample> read_all(ImuSource& source) {
  std::vector<ImuSample> samples;
  ImuSample s;
  while (source.read(s, milliseconds(1000)) == ReadStatus::kSample) samples.push_back(s);
  return samples;
}

SimConfig quiet_poses(std::vector<SimPose> poses, double rate_hz = 100.0) {
  SimConfig c;
  c.poses = std::move(poses);
  c.arw_deg_sqrt_h = 0.0;
  c.accel_noise_mg_sqrt_hz = 0.0;
  c.rate_hz = rate_hz;
  c.speed = PlaybackSpeed::max();
  return c;
}

TEST(SimMultiPose, ScheduleLengthIsHoldsPlusTransitions) {
  // GIVEN the 12-pose set with 60 s holds and 5 s turns
  SimConfig config;
  config.poses = calibration_poses_12(60.0, 5.0);
  // THEN the recording lasts 12 * 60 + 11 * 5 s; the first pose's transition does not count
  EXPECT_DOUBLE_EQ(schedule_duration_s(config), 775.0);
  EXPECT_EQ(frame_limit(config), 775000u);
  const PoseSchedule schedule(config);
  ASSERT_EQ(schedule.segments().size(), 23u);
  EXPECT_EQ(schedule.pose_count(), 12u);
  EXPECT_DOUBLE_EQ(schedule.hold_of(0).t_start_s, 0.0);
  EXPECT_DOUBLE_EQ(schedule.hold_of(1).t_start_s, 65.0);
  EXPECT_DOUBLE_EQ(schedule.hold_of(11).t_end_s, 775.0);
  // AND a single-pose config is one hold of duration_s, as before
  SimConfig single;
  single.duration_s = 30.0;
  EXPECT_DOUBLE_EQ(schedule_duration_s(single), 30.0);
  EXPECT_EQ(PoseSchedule(single).segments().size(), 1u);
}

TEST(SimMultiPose, HoldsReadEarthRateAndGravityOfEachPose) {
  // GIVEN three noise-free poses with biases at lat -33
  SimConfig config =
      quiet_poses({{10, 5, -3, 2.0, 1.0}, {200, -40, 120, 2.0, 1.0}, {-90, 89, 0, 2.0, 0.5}});
  config.lat_deg = -33.0;
  config.gyro_bias_deg_h = {1.0, -2.0, 0.5};
  config.accel_bias_mg = {3.0, 0.0, -1.0};
  const Earth earth = earth_at(-33.0);
  const Eigen::Vector3d bg = Eigen::Vector3d(1.0, -2.0, 0.5) * caltest::kRadSPerDegH;
  const Eigen::Vector3d ba = Eigen::Vector3d(3.0, 0.0, -1.0) * caltest::kM_S2PerMg;
  SimSampleSource source(config);
  const auto samples = read_all(source);
  ASSERT_EQ(samples.size(), 750u);  // (2 + 1 + 2 + 0.5 + 2) s at 100 Hz
  // WHEN looking at the samples inside each hold
  const double hold_start_s[] = {0.0, 3.0, 5.5};
  for (std::size_t p = 0; p < 3; ++p) {
    const Eigen::Matrix3d R = euler(config.poses[p]);
    const Eigen::Vector3d w = R.transpose() * earth.omega_n + bg;
    const Eigen::Vector3d f = -(R.transpose() * earth.g_n) + ba;
    for (std::size_t k = static_cast<std::size_t>(hold_start_s[p] * 100.0) + 1;
         k < static_cast<std::size_t>((hold_start_s[p] + 2.0) * 100.0) - 1; ++k) {
      // THEN they are the pose's truth plus the biases, to float32 precision
      for (int i = 0; i < 3; ++i) {
        const auto a = static_cast<std::size_t>(i);
        ASSERT_NEAR(samples[k].gyro_rad_s[a], w[i], kFloatRelative * w.norm()) << p << " " << k;
        ASSERT_NEAR(samples[k].accel_m_s2[a], f[i], kFloatRelative * f.norm()) << p << " " << k;
      }
    }
  }
}

TEST(SimMultiPose, TransitionRatesIntegrateToTheNextPose) {
  // GIVEN noise-free turns between very different attitudes (one of them 180 deg)
  const std::vector<SimPose> poses{{0, 0, 0, 1.0, 0.0},
                                   {100, 0, 180, 1.0, 3.0},
                                   {45, 90, 0, 1.0, 2.0},
                                   {160, -45, 45, 1.0, 4.0}};
  SimConfig config = quiet_poses(poses, 1000.0);
  const Earth earth = earth_at(config.lat_deg);
  SimSampleSource source(config);
  const auto samples = read_all(source);
  // WHEN the body rate relative to NED (gyro minus the earth rate) is integrated through
  // each transition, starting from the attitude of the pose before it
  const double dt = 1e-3;
  double t0 = 1.0;
  for (std::size_t p = 1; p < poses.size(); ++p) {
    Eigen::Matrix3d R = euler(poses[p - 1]);
    const auto k0 = static_cast<std::size_t>(std::llround(t0 / dt));
    const auto k1 = static_cast<std::size_t>(std::llround((t0 + poses[p].transition_s) / dt));
    for (std::size_t k = k0; k < k1; ++k) {
      const Eigen::Vector3d w(samples[k].gyro_rad_s[0], samples[k].gyro_rad_s[1],
                              samples[k].gyro_rad_s[2]);
      const Eigen::Vector3d w_nb = w - R.transpose() * earth.omega_n;
      R = R * Eigen::AngleAxisd(w_nb.norm() * dt, w_nb.normalized()).toRotationMatrix();
    }
    // THEN the attitude arrives at the next pose (midpoint sampling: error << 1 mrad)
    const Eigen::AngleAxisd error(euler(poses[p]).transpose() * R);
    EXPECT_LT(error.angle(), 1e-4) << "transition into pose " << p;
    // AND gravity rotates with the body: the accelerometer then reads the new pose's gravity
    const Eigen::Vector3d f(samples[k1 + 10].accel_m_s2[0], samples[k1 + 10].accel_m_s2[1],
                            samples[k1 + 10].accel_m_s2[2]);
    EXPECT_LT((f + euler(poses[p]).transpose() * earth.g_n).norm(), 1e-5);
    t0 += poses[p].transition_s + poses[p].hold_s;
  }
}

TEST(SimMultiPose, SampleSourceEqualsTheDecodedByteStream) {
  // GIVEN a noisy multi-pose config, and a single-pose one
  SimConfig multi;
  multi.poses = {{0, 0, 0, 0.5, 0.0}, {90, 30, -20, 0.5, 0.3}, {270, -10, 170, 0.4, 0.2}};
  multi.gyro_bias_deg_h = {2.0, 2.0, 2.0};
  multi.seed = 7;
  multi.speed = PlaybackSpeed::max();
  SimConfig single;
  single.heading_deg = 33.0;
  single.duration_s = 0.7;
  single.speed = PlaybackSpeed::max();
  single.rotation = RotationFormat::kRate;
  for (const SimConfig& config : {multi, single}) {
    // WHEN read through Format A bytes and the decoder, and through SimSampleSource
    auto bytes = make_sim_source(config);
    SimSampleSource direct(config);
    const auto a = read_all(*bytes);
    const auto b = read_all(direct);
    // THEN the samples are identical, bit for bit
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(a.size(), frame_limit(config));
    for (std::size_t k = 0; k < a.size(); ++k) {
      ASSERT_EQ(a[k].t_ns, b[k].t_ns) << k;
      ASSERT_EQ(a[k].gyro_rad_s, b[k].gyro_rad_s) << k;
      ASSERT_EQ(a[k].accel_m_s2, b[k].accel_m_s2) << k;
      ASSERT_EQ(a[k].sequence, b[k].sequence) << k;
      ASSERT_EQ(a[k].status, b[k].status) << k;
    }
    EXPECT_EQ(direct.health().frames_ok, a.size());
  }
}

TEST(SimMultiPose, DescribeNamesThePoses) {
  SimConfig config;
  config.poses = calibration_poses_12(60.0, 5.0);
  EXPECT_NE(SimSampleSource(config).describe().find("12 poses"), std::string::npos);
  EXPECT_NE(make_sim_source(config)->describe().find("12 poses"), std::string::npos);
}

TEST(SimPoseList, PresetsAndExplicitEntries) {
  EXPECT_EQ(parse_pose_list("cal12", 30.0, 4.0).size(), 12u);
  EXPECT_DOUBLE_EQ(parse_pose_list("cal12", 30.0, 4.0)[3].hold_s, 30.0);
  EXPECT_EQ(parse_pose_list("level4", 30.0, 4.0).size(), 4u);
  const auto poses = parse_pose_list("0,0,0; 90,10,-180,45 ;270,-90,0,20,8", 60.0, 5.0);
  ASSERT_EQ(poses.size(), 3u);
  EXPECT_DOUBLE_EQ(poses[0].hold_s, 60.0);
  EXPECT_DOUBLE_EQ(poses[1].heading_deg, 90.0);
  EXPECT_DOUBLE_EQ(poses[1].roll_deg, -180.0);
  EXPECT_DOUBLE_EQ(poses[1].hold_s, 45.0);
  EXPECT_DOUBLE_EQ(poses[1].transition_s, 5.0);
  EXPECT_DOUBLE_EQ(poses[2].pitch_deg, -90.0);
  EXPECT_DOUBLE_EQ(poses[2].transition_s, 8.0);
}

std::string error_of(const std::string& text) {
  try {
    (void)parse_pose_list(text, 60.0, 5.0);
  } catch (const SourceError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SimPoseList, BadEntriesAreNamed) {
  EXPECT_NE(error_of("cal13").find("unknown pose set 'cal13'; known sets: cal12, level4"),
            std::string::npos);
  EXPECT_NE(error_of("0,0,0;1,2").find("pose 2 '1,2': expected heading,pitch,roll"),
            std::string::npos);
  EXPECT_NE(error_of("0,95,0").find("pose 1 pitch"), std::string::npos) << error_of("0,95,0");
  EXPECT_NE(error_of("0,0,0,0").find("pose 1 hold"), std::string::npos) << error_of("0,0,0,0");
  EXPECT_NE(error_of("  ").find("empty pose list"), std::string::npos);
}

TEST(SimMultiPose, ValidateNamesTheBadPose) {
  SimConfig config;
  config.poses = calibration_poses_12(60.0, 5.0);
  config.poses[4].hold_s = 0.0;
  try {
    validate(config);
    FAIL() << "no error";
  } catch (const SourceError& e) {
    EXPECT_NE(std::string(e.what()).find("poses[4].hold_s = 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gyrocompass::hal::sim
