// StaticAligner behaviour on simulated scenarios: running estimate, motion, faults, invalid
// data, biases, restart, set_earth, and no allocation in add().

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "alloc_counter.hpp"
#include "gyrocompass/estimator/alignment/static_aligner.hpp"
#include "static_imu_sim.hpp"

namespace gyrocompass::estimator {
namespace {

using testing::angle_diff;
using testing::feed;
using testing::kDeg;
using testing::kPi;
using testing::StaticImuSim;
using testing::truth_rotation;

constexpr double kRate = 1000.0;

NoiseModel kvh() { return NoiseModel::kvh1750(); }

template <typename Case>
std::string param_name(const ::testing::TestParamInfo<Case>& p) {
  return p.param.name;
}

TEST(AlignmentState, GivenEachStateThenToStringGivesTheTopicName) {
  EXPECT_STREQ(to_string(AlignmentState::kWaiting), "WAITING");
  EXPECT_STREQ(to_string(AlignmentState::kCollecting), "COLLECTING");
  EXPECT_STREQ(to_string(AlignmentState::kAligned), "ALIGNED");
  EXPECT_STREQ(to_string(AlignmentState::kMotionDetected), "MOTION_DETECTED");
  EXPECT_STREQ(to_string(AlignmentState::kFault), "FAULT");
}

// --- configuration validation ---
struct BadConfig {
  const char* name;
  void (*mutate)(AlignerConfig&);
  const char* expected_text;
};

class AlignerConfigRejects : public ::testing::TestWithParam<BadConfig> {};

TEST_P(AlignerConfigRejects, GivenOutOfRangeFieldThenConstructorThrowsNamingIt) {
  AlignerConfig config;
  GetParam().mutate(config);
  try {
    const StaticAligner aligner(config, EarthModel(49.0, 0.0));
    FAIL() << "accepted " << GetParam().name;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().expected_text), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Fields, AlignerConfigRejects,
    ::testing::Values(
        BadConfig{"WindowTooShort", [](AlignerConfig& c) { c.window_s = 0.5; }, "window_s = 0.5"},
        BadConfig{"WindowTooLong", [](AlignerConfig& c) { c.window_s = 4000.0; }, "[1, 3600] s"},
        BadConfig{"WindowNaN",
                  [](AlignerConfig& c) { c.window_s = std::numeric_limits<double>::quiet_NaN(); },
                  "window_s"},
        BadConfig{"BlockZero", [](AlignerConfig& c) { c.block_s = 0.0; }, "block_s = 0"},
        BadConfig{"WindowShorterThanBlock",
                  [](AlignerConfig& c) {
                    c.window_s = 2.0;
                    c.block_s = 5.0;
                  },
                  "the window holds whole blocks"},
        BadConfig{"TooManyBlocks",
                  [](AlignerConfig& c) {
                    c.window_s = 3600.0;
                    c.block_s = 0.005;
                  },
                  "window_s / block_s = 720000"},
        BadConfig{"KTooSmall", [](AlignerConfig& c) { c.motion_k_sigma = 2.0; }, "motion_k_sigma"},
        BadConfig{"NegativeGyroFloor", [](AlignerConfig& c) { c.motion_gyro_floor_rad_s = -1.0; },
                  "motion_gyro_floor_rad_s"},
        BadConfig{"NegativeAccelFloor", [](AlignerConfig& c) { c.motion_accel_floor_m_s2 = -1.0; },
                  "motion_accel_floor_m_s2"},
        BadConfig{"ZeroTolerance", [](AlignerConfig& c) { c.gravity_tolerance = 0.0; },
                  "gravity_tolerance = 0 is outside (0, 1]"},
        BadConfig{"NegativeArw", [](AlignerConfig& c) { c.noise.gyro_arw_rad_sqrt_s = -1e-6; },
                  "noise.gyro_arw_rad_sqrt_s"},
        BadConfig{"InfiniteBias",
                  [](AlignerConfig& c) {
                    c.accel_bias_m_s2.y() = std::numeric_limits<double>::infinity();
                  },
                  "accel_bias_m_s2"}),
    param_name<BadConfig>);

// --- first sample, running estimate ---
TEST(StaticAligner, GivenTheLargestConfigurableWindowThenItIsAccepted) {
  AlignerConfig config;
  config.window_s = 3600.0;
  config.block_s = 0.01;  // 360000 blocks
  EXPECT_NO_THROW(StaticAligner(config, EarthModel(49.0, 0.0)));
}

TEST(StaticAligner, GivenNoDataThenWaitingWithoutAttitude) {
  const StaticAligner aligner(AlignerConfig{}, EarthModel(49.0, 0.0));
  const auto& s = aligner.solution();
  EXPECT_EQ(s.state, AlignmentState::kWaiting);
  EXPECT_FALSE(s.attitude_valid);
  EXPECT_EQ(s.progress, 0.0);
  EXPECT_EQ(s.uncertainty.heading_std_rad, kPi);
  EXPECT_TRUE(s.fault_reason.empty());
}

TEST(StaticAligner, GivenFirstSampleThenCollectingAndAttitudeAfterTheFirstBlock) {
  const EarthModel earth(49.0, 0.0);
  StaticAligner aligner(AlignerConfig{}, earth);
  StaticImuSim sim(earth, kvh(), kRate, 1);
  sim.set_attitude(truth_rotation(0.02, -0.01, 1.0));
  EXPECT_EQ(aligner.add(sim.next()), AlignmentState::kCollecting);
  EXPECT_FALSE(aligner.solution().attitude_valid);
  EXPECT_EQ(aligner.solution().samples, 0u);
  feed(aligner, sim, 0.099);  // 100 samples: the first block closes
  EXPECT_TRUE(aligner.solution().attitude_valid);
  EXPECT_EQ(aligner.solution().samples, 100u);
  EXPECT_NEAR(aligner.solution().averaging_s, 0.1, 1e-12);
  EXPECT_EQ(aligner.solution().t_ns, 99'000'000);
}

struct RunningCase {
  double rate_hz;
  double latitude_deg;
  double heading_deg;
};

class AlignerRunningEstimate : public ::testing::TestWithParam<RunningCase> {};

TEST_P(AlignerRunningEstimate, GivenStillImuThenProgressRisesSigmaShrinksAndAlignedAtWindow) {
  // GIVEN a still KVH 1750 at some rate (the field unit ran at 962.4 Hz instead of 1000 Hz)
  const auto c = GetParam();
  const EarthModel earth(c.latitude_deg, 0.0);
  AlignerConfig config;
  StaticAligner aligner(config, earth);
  StaticImuSim sim(earth, kvh(), c.rate_hz, 7);
  const double heading = c.heading_deg * kDeg;
  sim.set_attitude(truth_rotation(1.5 * kDeg, -2.0 * kDeg, heading));

  // WHEN 40 s of data are fed, watching every solution update
  double last_progress = 0.0;
  double sigma_sqrt_t = 0.0;
  double aligned_at_s = -1.0;
  std::uint64_t last_samples = 0;
  const auto n = static_cast<std::uint64_t>(40.0 * c.rate_hz);
  for (std::uint64_t i = 0; i < n; ++i) {
    const ImuMeasurement m = sim.next();
    const AlignmentState state = aligner.add(m);
    const auto& s = aligner.solution();
    ASSERT_TRUE(state == AlignmentState::kCollecting || state == AlignmentState::kAligned)
        << to_string(state) << " " << s.fault_reason;
    const double data_s = static_cast<double>(i + 1) / c.rate_hz;
    if (s.samples == last_samples && state != AlignmentState::kAligned) {
      continue;
    }
    last_samples = s.samples;
    ASSERT_TRUE(s.attitude_valid);
    // THEN progress never falls and reaches 1
    EXPECT_GE(s.progress, last_progress);
    last_progress = s.progress;
    // AND averaging time = samples * period, the sigma ~ 1/sqrt(T)
    EXPECT_NEAR(s.averaging_s, static_cast<double>(s.samples) / c.rate_hz, 1e-6);
    const double k = s.uncertainty.heading_std_rad * std::sqrt(s.averaging_s);
    if (sigma_sqrt_t == 0.0) {
      sigma_sqrt_t = k;
    }
    EXPECT_NEAR(k, sigma_sqrt_t, 1e-6 * sigma_sqrt_t);
    EXPECT_GE(s.attitude.heading_rad, 0.0);
    EXPECT_LT(s.attitude.heading_rad, 2.0 * kPi);
    // AND the running estimate is honest: within 4 sigma of the truth at every update
    EXPECT_LT(std::abs(angle_diff(s.attitude.heading_rad, heading)),
              4.0 * s.uncertainty.heading_std_rad)
        << "at " << data_s << " s";
    if (state == AlignmentState::kAligned && aligned_at_s < 0.0) {
      aligned_at_s = data_s;
      EXPECT_EQ(s.progress, 1.0);
    }
    if (aligned_at_s < 0.0) {
      EXPECT_LT(s.progress, 1.0);
    }
  }
  // AND COLLECTING turns ALIGNED once window_s of data are averaged, within one block
  EXPECT_GE(aligned_at_s, config.window_s - 0.5 / c.rate_hz);
  EXPECT_LE(aligned_at_s, config.window_s + config.block_s + 1.0 / c.rate_hz);
  // AND the sliding window then holds window_s (whole blocks), not everything seen
  EXPECT_NEAR(aligner.solution().averaging_s, config.window_s, config.block_s);
  EXPECT_EQ(aligner.solution().samples_total, n);
}

INSTANTIATE_TEST_SUITE_P(Rates, AlignerRunningEstimate,
                         ::testing::Values(RunningCase{1000.0, 49.0, 30.0},
                                           RunningCase{962.4, 49.0, 359.9},
                                           RunningCase{100.0, -30.0, 181.0},
                                           RunningCase{1000.0, 70.0, 0.05}));

TEST(StaticAligner, GivenExactly30sAt1kHzThenAlignedOnTheLastSampleWithProgressOne) {
  const EarthModel earth(49.0, 0.0);
  StaticAligner aligner(AlignerConfig{}, earth);
  StaticImuSim sim(earth, kvh(), kRate, 3);
  feed(aligner, sim, 29.999);
  EXPECT_EQ(aligner.solution().state, AlignmentState::kCollecting);
  EXPECT_NEAR(aligner.solution().averaging_s, 29.9, 1e-9);
  EXPECT_EQ(aligner.add(sim.next()), AlignmentState::kAligned);  // sample 30000
  EXPECT_EQ(aligner.solution().samples, 30000u);
  EXPECT_NEAR(aligner.solution().averaging_s, 30.0, 1e-9);
  EXPECT_EQ(aligner.solution().progress, 1.0);
}

// --- motion ---
enum class MotionKind { kTurn, kTiltStep };
struct MotionCase {
  const char* name;
  MotionKind kind;
  double rate_deg_s;  // kTurn: heading rate
  double duration_s;  // kTurn: how long
  double d_roll_deg;  // kTiltStep
  double d_pitch_deg;
  const char* sensor;  // expected in the reason
};

class AlignerMotion : public ::testing::TestWithParam<MotionCase> {};

TEST_P(AlignerMotion, GivenAlignedImuWhenItMovesThenWindowRestartsAndRealignsToTheNewAttitude) {
  const auto c = GetParam();
  const EarthModel earth(49.0, 0.0);
  StaticAligner aligner(AlignerConfig{}, earth);
  StaticImuSim sim(earth, kvh(), kRate, 11);
  const double roll0 = 0.5 * kDeg;
  const double pitch0 = -1.0 * kDeg;
  const double heading0 = 100.0 * kDeg;
  sim.set_attitude(truth_rotation(roll0, pitch0, heading0));
  // GIVEN a still, aligned IMU
  feed(aligner, sim, 31.0);
  ASSERT_EQ(aligner.solution().state, AlignmentState::kAligned);
  ASSERT_EQ(aligner.solution().motion_restarts, 0u);

  // WHEN it turns or is tilted
  double heading1 = heading0;
  double roll1 = roll0;
  double pitch1 = pitch0;
  bool saw_motion = false;
  if (c.kind == MotionKind::kTurn) {
    sim.set_heading_rate(c.rate_deg_s * kDeg);
    const auto n = static_cast<int>(std::llround(c.duration_s * kRate));
    for (int i = 0; i < n; ++i) {
      saw_motion |= aligner.add(sim.next()) == AlignmentState::kMotionDetected;
    }
    sim.set_heading_rate(0.0);
    heading1 = heading0 + c.rate_deg_s * kDeg * c.duration_s;
    ASSERT_LT((sim.attitude() - truth_rotation(roll0, pitch0, heading1)).norm(), 1e-9);
  } else {
    roll1 += c.d_roll_deg * kDeg;
    pitch1 += c.d_pitch_deg * kDeg;
    sim.set_attitude(truth_rotation(roll1, pitch1, heading0));
    feed(aligner, sim, 0.1);
    saw_motion = aligner.solution().state == AlignmentState::kMotionDetected;
  }
  // THEN motion is detected once, with a reason naming the sensor, and the window is empty
  EXPECT_TRUE(saw_motion);
  EXPECT_EQ(aligner.solution().motion_restarts, 1u);
  EXPECT_EQ(aligner.solution().state, AlignmentState::kMotionDetected);
  EXPECT_NE(aligner.solution().fault_reason.find(c.sensor), std::string::npos)
      << aligner.solution().fault_reason;
  EXPECT_FALSE(aligner.solution().attitude_valid);
  EXPECT_EQ(aligner.solution().samples, 0u);

  // AND when it is still again, a new window starts and aligns to the NEW attitude
  feed(aligner, sim, 0.2);
  EXPECT_EQ(aligner.solution().state, AlignmentState::kCollecting);
  EXPECT_TRUE(aligner.solution().fault_reason.empty());
  feed(aligner, sim, 30.0);
  const auto& s = aligner.solution();
  ASSERT_EQ(s.state, AlignmentState::kAligned);
  EXPECT_EQ(s.motion_restarts, 1u);
  const double sigma = s.uncertainty.heading_std_rad;
  EXPECT_LT(std::abs(angle_diff(s.attitude.heading_rad, heading1)), 3.0 * sigma)
      << "heading " << s.attitude.heading_rad / kDeg << " truth " << heading1 / kDeg;
  EXPECT_LT(std::abs(s.attitude.roll_rad - roll1), 3.0 * s.uncertainty.roll_std_rad + 1e-9);
  EXPECT_LT(std::abs(s.attitude.pitch_rad - pitch1), 3.0 * s.uncertainty.pitch_std_rad + 1e-9);
}

INSTANTIATE_TEST_SUITE_P(
    Moves, AlignerMotion,
    ::testing::Values(
        MotionCase{"Turn10DegPerSFor1s", MotionKind::kTurn, 10.0, 1.0, 0, 0, "gyro"},
        MotionCase{"TurnBack45DegPerSFor2s", MotionKind::kTurn, -45.0, 2.0, 0, 0, "gyro"},
        MotionCase{"SlowTurn0p5DegPerSFor4s", MotionKind::kTurn, 0.5, 4.0, 0, 0, "gyro"},
        MotionCase{"RollStep0p5Deg", MotionKind::kTiltStep, 0, 0, 0.5, 0.0, "accel y"},
        MotionCase{"PitchStepMinus2Deg", MotionKind::kTiltStep, 0, 0, 0.0, -2.0, "accel x"}),
    param_name<MotionCase>);

TEST(StaticAligner, GivenMotionBeforeAnyWindowThenTheEarthRateCheckCatchesIt) {
  const EarthModel earth(49.0, 0.0);
  StaticAligner aligner(AlignerConfig{}, earth);
  StaticImuSim sim(earth, kvh(), kRate, 5);
  sim.set_heading_rate(2.0 * kDeg);  // turning from the first sample on
  feed(aligner, sim, 0.5);
  EXPECT_EQ(aligner.solution().state, AlignmentState::kMotionDetected);
  EXPECT_EQ(aligner.solution().motion_restarts, 1u);
  EXPECT_NE(aligner.solution().fault_reason.find("earth rate"), std::string::npos);
}

class AlignerFalseAlarm : public ::testing::TestWithParam<std::tuple<std::uint64_t, double>> {};

TEST_P(AlignerFalseAlarm, GivenStillKvh1750For300sThenNoMotionIsDetected) {
  // GIVEN a still KVH 1750 (white noise at the datasheet densities) for 300 s
  const auto [seed, lat_deg] = GetParam();
  const EarthModel earth(lat_deg, 0.0);
  StaticAligner aligner(AlignerConfig{}, earth);
  StaticImuSim sim(earth, kvh(), kRate, seed);
  sim.set_attitude(truth_rotation(0.3, -0.4, static_cast<double>(seed)));
  // WHEN it is fed, THEN it never leaves COLLECTING/ALIGNED and stays ALIGNED after 30 s
  for (int i = 0; i < 300'000; ++i) {
    const AlignmentState state = aligner.add(sim.next());
    if (i >= 29'999) {  // the 30000th sample completes the 30 s window
      ASSERT_EQ(state, AlignmentState::kAligned)
          << "sample " << i << ": " << aligner.solution().fault_reason;
    } else {
      ASSERT_EQ(state, AlignmentState::kCollecting)
          << "sample " << i << ": " << aligner.solution().fault_reason;
    }
  }
  EXPECT_EQ(aligner.solution().motion_restarts, 0u);
}

INSTANTIATE_TEST_SUITE_P(Seeds, AlignerFalseAlarm,
                         ::testing::Values(std::make_tuple(101u, 49.0), std::make_tuple(202u, 0.0),
                                           std::make_tuple(303u, -75.0)));

// --- faults, invalid data, biases ---
struct UnitMistake {
  const char* name;
  double accel_scale;  // applied to m/s^2 values
  const char* magnitude_text;
};

class AlignerGravityFault : public ::testing::TestWithParam<UnitMistake> {};

TEST_P(AlignerGravityFault, GivenAccelerometerInWrongUnitsThenFaultWithReasonAndRecovery) {
  const auto c = GetParam();
  const EarthModel earth(49.0, 0.0);
  StaticAligner aligner(AlignerConfig{}, earth);
  StaticImuSim sim(earth, kvh(), kRate, 17);
  sim.set_attitude(truth_rotation(0.0, 0.0, 0.7));
  // GIVEN an aligned IMU WHEN the accelerometer is read in the wrong unit
  feed(aligner, sim, 31.0);
  ASSERT_EQ(aligner.solution().state, AlignmentState::kAligned);
  for (int i = 0; i < 200; ++i) {
    ImuMeasurement m = sim.next();
    m.accel_m_s2 *= c.accel_scale;
    aligner.add(m);
  }
  // THEN FAULT, with a reason giving the measured and expected magnitudes and a hint at units
  const auto& s = aligner.solution();
  EXPECT_EQ(s.state, AlignmentState::kFault);
  EXPECT_FALSE(s.attitude_valid);
  EXPECT_EQ(s.samples, 0u);
  EXPECT_NE(s.fault_reason.find(c.magnitude_text), std::string::npos) << s.fault_reason;
  EXPECT_NE(s.fault_reason.find("9.80"), std::string::npos) << s.fault_reason;
  EXPECT_NE(s.fault_reason.find("units"), std::string::npos) << s.fault_reason;
  EXPECT_NEAR(s.accel_mean_m_s2.norm(), c.accel_scale * earth.gravity_m_s2(),
              0.02 + 0.01 * c.accel_scale);
  // AND it recovers once the data are sane again
  feed(aligner, sim, 0.2);
  EXPECT_EQ(aligner.solution().state, AlignmentState::kCollecting);
  EXPECT_TRUE(aligner.solution().fault_reason.empty());
  feed(aligner, sim, 30.0);
  EXPECT_EQ(aligner.solution().state, AlignmentState::kAligned);
  EXPECT_EQ(aligner.solution().motion_restarts, 0u);
}

INSTANTIATE_TEST_SUITE_P(Units, AlignerGravityFault,
                         ::testing::Values(UnitMistake{"InG", 1.0 / testing::kStandardGravity,
                                                       "is 0.99"},
                                           UnitMistake{"InFeetPerS2", 1.0 / 0.3048, "is 32.1"},
                                           UnitMistake{"FreeFall", 0.0, "is 0 m/s^2"},
                                           UnitMistake{"TenPercentHigh", 1.1, "is 10.7"}),
                         param_name<UnitMistake>);

TEST(StaticAligner, GivenInvalidAndNonFiniteSamplesThenTheyAreCountedAndIgnored) {
  // GIVEN the same still stream twice, once with garbage samples interleaved
  const EarthModel earth(49.0, 0.0);
  StaticAligner clean(AlignerConfig{}, earth);
  StaticAligner dirty(AlignerConfig{}, earth);
  StaticImuSim sim(earth, kvh(), kRate, 23);
  sim.set_attitude(truth_rotation(0.1, 0.05, 4.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::uint64_t inserted = 0;
  for (int i = 0; i < 31'000; ++i) {
    const ImuMeasurement m = sim.next();
    clean.add(m);
    dirty.add(m);
    if (i % 7 == 3) {  // invalid status bits, absurd values, odd timestamp
      ImuMeasurement bad = m;
      bad.valid = false;
      bad.gyro_rad_s.setConstant(5.0);
      bad.accel_m_s2.setConstant(-1e3);
      bad.t_ns = m.t_ns + 400'000'000;
      dirty.add(bad);
      ++inserted;
    }
    if (i % 101 == 50) {  // valid flag but NaN / Inf values
      ImuMeasurement bad = m;
      bad.gyro_rad_s.y() = nan;
      dirty.add(bad);
      bad = m;
      bad.accel_m_s2.z() = -inf;
      dirty.add(bad);
      inserted += 2;
    }
  }
  // THEN the answers are identical and the garbage is counted
  const auto& a = clean.solution();
  const auto& b = dirty.solution();
  EXPECT_EQ(b.state, AlignmentState::kAligned);
  EXPECT_EQ(b.invalid_samples, inserted);
  EXPECT_EQ(b.samples_total, 31'000u + inserted);
  EXPECT_EQ(a.invalid_samples, 0u);
  EXPECT_EQ(b.samples, a.samples);
  EXPECT_EQ(b.attitude.heading_rad, a.attitude.heading_rad);
  EXPECT_EQ(b.attitude.R_nb, a.attitude.R_nb);
  EXPECT_EQ(b.averaging_s, a.averaging_s);
  EXPECT_TRUE(std::isfinite(b.attitude.heading_rad));
}

TEST(StaticAligner, GivenBiasedSensorWithThatBiasConfiguredThenTheUnbiasedAnswer) {
  const EarthModel earth(49.0, 0.0);
  const Eigen::Vector3d gyro_bias(3.0e-5, 2.0e-5, -1.0e-5);  // 2-6 deg/h: tens of degrees
  const Eigen::Vector3d accel_bias(0.05, -0.03, 0.08);
  AlignerConfig with_bias;
  with_bias.gyro_bias_rad_s = gyro_bias;
  with_bias.accel_bias_m_s2 = accel_bias;
  StaticAligner reference(AlignerConfig{}, earth);
  StaticAligner corrected(with_bias, earth);
  StaticAligner uncorrected(AlignerConfig{}, earth);
  StaticImuSim sim(earth, kvh(), kRate, 29);
  const double heading = 222.0 * kDeg;
  sim.set_attitude(truth_rotation(3.0 * kDeg, 1.0 * kDeg, heading));
  for (int i = 0; i < 30'000; ++i) {
    const ImuMeasurement m = sim.next();
    reference.add(m);
    ImuMeasurement biased = m;
    biased.gyro_rad_s += gyro_bias;
    biased.accel_m_s2 += accel_bias;
    corrected.add(biased);
    uncorrected.add(biased);
  }
  ASSERT_EQ(corrected.solution().state, AlignmentState::kAligned);
  EXPECT_NEAR(angle_diff(corrected.solution().attitude.heading_rad,
                         reference.solution().attitude.heading_rad),
              0.0, 1e-9);
  EXPECT_LT((corrected.solution().attitude.R_nb - reference.solution().attitude.R_nb).norm(), 1e-9);
  EXPECT_LT((corrected.solution().accel_mean_m_s2 - reference.solution().accel_mean_m_s2).norm(),
            1e-9);
  // and the bias matters: without it the heading is off by far more than sigma
  EXPECT_GT(std::abs(angle_diff(uncorrected.solution().attitude.heading_rad, heading)), 5.0 * kDeg);
}

TEST(StaticAligner, GivenRestartThenWaitingWithCountersKept) {
  const EarthModel earth(49.0, 0.0);
  StaticAligner aligner(AlignerConfig{}, earth);
  StaticImuSim sim(earth, kvh(), kRate, 31);
  feed(aligner, sim, 5.0);
  ImuMeasurement bad = sim.next();
  bad.valid = false;
  aligner.add(bad);
  aligner.restart();
  const auto& s = aligner.solution();
  EXPECT_EQ(s.state, AlignmentState::kWaiting);
  EXPECT_FALSE(s.attitude_valid);
  EXPECT_EQ(s.samples, 0u);
  EXPECT_EQ(s.progress, 0.0);
  EXPECT_EQ(s.samples_total, 5001u);
  EXPECT_EQ(s.invalid_samples, 1u);
  feed(aligner, sim, 1.0);
  EXPECT_EQ(aligner.solution().state, AlignmentState::kCollecting);
  EXPECT_NEAR(aligner.solution().averaging_s, 1.0, 0.1 + 1e-9);
}

TEST(StaticAligner, GivenNewPositionThenSigmaAndGravityFollowAndTheAverageIsKept) {
  const EarthModel lat49(49.0, 0.0);
  const EarthModel lat0(0.0, 0.0);
  StaticAligner aligner(AlignerConfig{}, lat49);
  StaticImuSim sim(lat49, kvh(), kRate, 37);
  feed(aligner, sim, 10.0);
  const AlignmentSolution before = aligner.solution();
  aligner.set_earth(lat0);
  const auto& after = aligner.solution();
  EXPECT_EQ(aligner.earth().latitude_deg(), 0.0);
  EXPECT_EQ(after.samples, before.samples);
  EXPECT_EQ(after.attitude.heading_rad, before.attitude.heading_rad);
  // sigma scales with 1/cos(lat) (the tilt term vanishes at the equator)
  EXPECT_NEAR(after.uncertainty.heading_std_rad / before.uncertainty.heading_std_rad,
              std::cos(49.0 * kDeg), 1e-3);
}

TEST(StaticAligner, GivenStreamingThenAddNeverAllocates) {
  {  // the counter itself works: one call of the global operator new (not elidable) is one count
    testing::AllocationCounter probe;
    ::operator delete(::operator new(64));
    EXPECT_EQ(probe.count(), 1);
  }
  const EarthModel earth(49.0, 0.0);
  StaticAligner aligner(AlignerConfig{}, earth);
  StaticImuSim sim(earth, kvh(), kRate, 41);
  std::vector<ImuMeasurement> samples;
  samples.reserve(40'000);
  for (int i = 0; i < 40'000; ++i) {
    samples.push_back(sim.next());
  }
  // motion (long reason text), a fault, invalid samples, a gap, time running backwards
  for (int i = 31'000; i < 31'500; ++i) {
    samples[static_cast<std::size_t>(i)].gyro_rad_s.z() += 0.2;
  }
  for (int i = 33'000; i < 33'300; ++i) {
    samples[static_cast<std::size_t>(i)].accel_m_s2 /= testing::kStandardGravity;
  }
  samples[34'000].valid = false;
  samples[34'001].gyro_rad_s.x() = std::numeric_limits<double>::quiet_NaN();
  for (int i = 35'000; i < 40'000; ++i) {
    samples[static_cast<std::size_t>(i)].t_ns += 2'000'000'000;
  }
  samples[38'000].t_ns -= 10'000'000'000;
  testing::AllocationCounter counter;
  bool saw_motion = false;
  bool saw_fault = false;
  for (const auto& m : samples) {
    const AlignmentState state = aligner.add(m);
    saw_motion |= state == AlignmentState::kMotionDetected;
    saw_fault |= state == AlignmentState::kFault;
  }
  aligner.restart();
  EXPECT_EQ(counter.count(), 0);
  EXPECT_TRUE(saw_motion);
  EXPECT_TRUE(saw_fault);
}

}  // namespace
}  // namespace gyrocompass::estimator
