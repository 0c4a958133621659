// The simulator through the whole byte path (SimChannel -> Format A -> KvhDecoder): noise-free
// samples equal SimTruth to float32 precision; durations, sequence and pacing.
#include "gyrocompass/hal/sim/sim_source.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "gyrocompass/hal/sim/sim_truth.hpp"

namespace gyrocompass::hal::sim {
namespace {

using std::chrono::milliseconds;

/// float32 keeps 24 bits: a decoded value is within 2^-23 of the truth, relative.
constexpr double kFloatRelative = 1.2e-7;

std::vector<ImuSample> read_all(ImuSource& source, std::size_t limit = 100'000'000) {
  std::vector<ImuSample> samples;
  ImuSample sample;
  while (samples.size() < limit) {
    const ReadStatus status = source.read(sample, milliseconds(1000));
    if (status != ReadStatus::kSample) {
      EXPECT_EQ(status, ReadStatus::kEndOfStream);
      break;
    }
    samples.push_back(sample);
  }
  return samples;
}

SimConfig quiet(double heading, double pitch, double roll, double lat) {
  SimConfig c;
  c.heading_deg = heading;
  c.pitch_deg = pitch;
  c.roll_deg = roll;
  c.lat_deg = lat;
  c.arw_deg_sqrt_h = 0.0;
  c.accel_noise_mg_sqrt_hz = 0.0;
  c.speed = PlaybackSpeed::max();
  c.duration_s = 0.2;
  return c;
}

struct StreamCase {
  double heading, pitch, roll, lat, rate_hz;
  RotationFormat rotation;
};

class SimNoiseFree : public ::testing::TestWithParam<StreamCase> {};

TEST_P(SimNoiseFree, DecodedSamplesEqualTheTruth) {
  // GIVEN a noise-free simulation at some attitude, latitude, rate and gyro format
  const auto p = GetParam();
  SimConfig config = quiet(p.heading, p.pitch, p.roll, p.lat);
  config.rate_hz = p.rate_hz;
  config.rotation = p.rotation;
  const SimTruth truth = sim_truth(config);
  auto source = make_sim_source(config);
  // WHEN decoded
  const auto samples = read_all(*source);
  // THEN round(0.2 s * rate) samples, each equal to the truth to float32 precision
  ASSERT_EQ(samples.size(), static_cast<std::size_t>(std::llround(0.2 * p.rate_hz)));
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const ImuSample& s = samples[k];
    ASSERT_EQ(s.t_ns, std::llround(static_cast<double>(k) * 1e9 / p.rate_hz)) << k;
    ASSERT_EQ(s.sequence, k % 128);
    ASSERT_EQ(s.status, kStatusAllValid);
    ASSERT_EQ(s.temperature_c, 40.0);
    for (int i = 0; i < 3; ++i) {
      const auto a = static_cast<std::size_t>(i);
      ASSERT_NEAR(s.gyro_rad_s[a], truth.gyro_rad_s[i],
                  kFloatRelative * std::abs(truth.gyro_rad_s[i]) + 1e-18)
          << "gyro axis " << i << " sample " << k;
      ASSERT_NEAR(s.accel_m_s2[a], truth.accel_m_s2[i],
                  kFloatRelative * std::abs(truth.accel_m_s2[i]) + 1e-15)
          << "accel axis " << i << " sample " << k;
    }
  }
  const auto health = source->health();
  EXPECT_EQ(health.frames_ok, samples.size());
  EXPECT_EQ(
      health.crc_errors + health.bytes_discarded + health.sequence_gaps + health.truncated_bytes,
      0u);
}

INSTANTIATE_TEST_SUITE_P(
    AttitudesLatitudesRates, SimNoiseFree,
    ::testing::Values(StreamCase{0, 0, 0, 49, 1000, RotationFormat::kDelta},
                      StreamCase{45, 0, 0, 49, 1000, RotationFormat::kDelta},
                      StreamCase{123.4, 3, -2, 49, 1000, RotationFormat::kRate},
                      StreamCase{-90, -15, 30, -60, 500, RotationFormat::kDelta},
                      StreamCase{200, 60, 170, 10, 100, RotationFormat::kDelta},
                      StreamCase{300, 1, 1, 85, 962.4, RotationFormat::kRate},
                      StreamCase{10, -2, 4, 0, 10000, RotationFormat::kDelta}));

TEST(SimSource, BiasesAreAddedToTheTruth) {
  SimConfig config = quiet(30, 1, -1, 49);
  config.gyro_bias_deg_h = {1.0, 2.0, -3.0};
  config.accel_bias_mg = {0.5, -1.0, 2.0};
  const SimTruth truth = sim_truth(config);
  auto source = make_sim_source(config);
  const auto samples = read_all(*source);
  ASSERT_EQ(samples.size(), 200u);
  const double deg_h = std::numbers::pi / 180.0 / 3600.0;  // rad/s per deg/h
  const double mg = 9.80665e-3;                            // m/s^2 per mg
  const std::array<double, 3> gyro_bias{1.0 * deg_h, 2.0 * deg_h, -3.0 * deg_h};
  const std::array<double, 3> accel_bias{0.5 * mg, -1.0 * mg, 2.0 * mg};
  for (const auto& s : samples) {
    for (std::size_t a = 0; a < 3; ++a) {
      const double gyro = truth.gyro_rad_s[static_cast<int>(a)] + gyro_bias[a];
      const double accel = truth.accel_m_s2[static_cast<int>(a)] + accel_bias[a];
      ASSERT_NEAR(s.gyro_rad_s[a], gyro, kFloatRelative * std::abs(gyro));
      ASSERT_NEAR(s.accel_m_s2[a], accel, kFloatRelative * std::abs(accel));
    }
  }
}

TEST(SimSource, DurationGivesExactlyRoundDurationTimesRateSamples) {
  struct Case {
    double duration_s, rate_hz;
    std::size_t expected;
  };
  for (const Case c : {Case{0.25, 1000, 250}, Case{0.0125, 400, 5}, Case{2.0, 962.4, 1925},
                       Case{1.0, 1, 1}, Case{0.3, 10000, 3000}}) {
    SimConfig config = quiet(0, 0, 0, 49);
    config.duration_s = c.duration_s;
    config.rate_hz = c.rate_hz;
    config.arw_deg_sqrt_h = 0.012;  // noise on: does not change the count
    auto source = make_sim_source(config);
    EXPECT_EQ(read_all(*source).size(), c.expected) << c.duration_s << " s at " << c.rate_hz;
    ImuSample sample;
    EXPECT_EQ(source->read(sample, milliseconds(0)), ReadStatus::kEndOfStream);
    EXPECT_EQ(source->read(sample, milliseconds(0)), ReadStatus::kEndOfStream);
    EXPECT_EQ(source->health().truncated_bytes, 0u);
  }
}

TEST(SimSource, ZeroDurationIsUnlimited) {
  SimConfig config = quiet(0, 0, 0, 49);
  config.duration_s = 0.0;
  auto source = make_sim_source(config);
  ImuSample sample;
  for (int k = 0; k < 300'000; ++k) {
    ASSERT_EQ(source->read(sample, milliseconds(0)), ReadStatus::kSample) << k;
  }
  EXPECT_EQ(sample.t_ns, 299'999LL * 1'000'000);
}

TEST(SimSource, DefaultSpeedIsRealTime) {
  // GIVEN the default speed (a live device) and 50 ms of data
  SimConfig config;
  config.duration_s = 0.05;
  auto source = make_sim_source(config);
  const auto start = std::chrono::steady_clock::now();
  // WHEN read THEN the last sample (t = 49 ms) is not delivered before 49 ms of wall time
  EXPECT_EQ(read_all(*source).size(), 50u);
  EXPECT_GE(std::chrono::steady_clock::now() - start, milliseconds(49));
  EXPECT_NE(source->describe().find("speed realtime"), std::string::npos) << source->describe();
}

TEST(SimSource, DescribeNamesTheScenario) {
  SimConfig config = quiet(45, 0, 0, 49);
  auto source = make_sim_source(config);
  const std::string text = source->describe();
  EXPECT_NE(text.find("sim heading 45 deg"), std::string::npos) << text;
  EXPECT_NE(text.find("@ 1000 Hz, delta, speed max"), std::string::npos) << text;
  EXPECT_EQ(source->nominal_rate_hz(), 1000.0);
}

TEST(SimSource, InvalidConfigThrowsAtConstruction) {
  SimConfig config;
  config.lat_deg = 91;
  try {
    (void)make_sim_source(config);
    FAIL();
  } catch (const SourceError& e) {
    EXPECT_STREQ(e.what(), "invalid simulator setting lat_deg = 91: expected [-90, 90] deg");
  }
  config = SimConfig{};
  config.duration_s = 1e-4;
  EXPECT_THROW((void)make_sim_source(config), SourceError);
  config = SimConfig{};
  config.rate_hz = 0;
  EXPECT_THROW((void)make_sim_source(config), SourceError);
}

}  // namespace
}  // namespace gyrocompass::hal::sim
