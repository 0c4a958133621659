// FilterAligner on simulated still, swaying, turned and faulty data: heading against the
// trajectory's truth with the filter's own sigma, bias estimates against the simulated biases,
// states and reasons, configuration errors, no allocation in add().

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "alloc_counter.hpp"
#include "gyrocompass/estimator/alignment/aligner.hpp"
#include "scenarios.hpp"

namespace gyrocompass::moving_base {
namespace {

using estimator::AlignmentState;
using estimator::BaseMotion;
using estimator::EarthModel;
using estimator::FilterAligner;
using estimator::FilterConfig;

struct Stats {
  double rms_deg = 0.0;
  double worst_ratio = 0.0;  // max |error| / sigma
  int n = 0;
};

Stats campaign(Scenario (*make)(std::uint64_t, double, double), int seeds, double t_s) {
  Stats st;
  double sum = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const Scenario s = make(static_cast<std::uint64_t>(seed), t_s, 0.01);
    FilterAligner filter(s.filter, EarthModel(s.lat_deg, s.height_m));
    const auto checks = run(s, filter, {t_s});
    EXPECT_EQ(checks.size(), 1U);
    if (checks.empty()) continue;
    const Check& c = checks.front();
    EXPECT_TRUE(c.valid) << s.name << " seed " << seed;
    sum += c.heading_error_deg * c.heading_error_deg;
    st.worst_ratio = std::max(st.worst_ratio, std::abs(c.heading_error_deg) / c.heading_std_deg);
    ++st.n;
  }
  st.rms_deg = st.n > 0 ? std::sqrt(sum / st.n) : 0.0;
  return st;
}

TEST(FilterAligner, StillBaseIsAlignedAfterTheWindowNearTheNoiseFloorWithAnHonestSigma) {
  // 12 seeds: the RMS of 12 errors scatters by about 20 %, hence the margins.
  const Stats st = campaign(&still, 12, 30.0);
  EXPECT_LT(st.rms_deg, 1.4 * floor_deg(30.0));
  EXPECT_LT(st.worst_ratio, 3.5);
  const Scenario s = still(1, 30.0);
  FilterAligner filter(s.filter, EarthModel(49.0, 0.0));
  static_cast<void>(run(s, filter, {}));
  EXPECT_EQ(filter.solution().state, AlignmentState::kAligned);
  EXPECT_EQ(filter.status().motion, BaseMotion::kStill);
  EXPECT_TRUE(filter.status().coarse_from_still);
  EXPECT_NEAR(filter.solution().uncertainty.heading_std_rad / kDeg, floor_deg(30.0),
              0.15 * floor_deg(30.0));
}

TEST(FilterAligner, OnAStillBaseTheTiltSigmaStaysAtTheAccelerometerBiasItCannotSeparate) {
  // Without a turn the accelerometers see tilt and horizontal bias only together: the tilt
  // sigma cannot fall below the bias prior over g, however long the base stays still. A filter
  // whose Jacobian turns with its own heading corrections believes otherwise (its sigma fell to
  // 0.92 of it in 150 s while the error stayed; tilt NEES 1.4 per axis over 200 seeds).
  for (std::uint64_t seed : {1U, 2U, 3U}) {
    const Scenario s = still(seed, 150.0);
    FilterAligner filter(s.filter, EarthModel(s.lat_deg, s.height_m));
    const auto checks = run(s, filter, {150.0});
    ASSERT_EQ(checks.size(), 1U);
    const Eigen::Matrix3d& P = filter.solution().uncertainty.covariance_rpy_rad2;
    const double g_m_s2 = EarthModel(s.lat_deg, s.height_m).gravity_n_m_s2().norm();
    const double floor_rad = s.filter.accel_bias_prior_m_s2 / g_m_s2;
    EXPECT_GT(std::sqrt(P(0, 0)), 0.97 * floor_rad) << "roll, seed " << seed;
    EXPECT_GT(std::sqrt(P(1, 1)), 0.97 * floor_rad) << "pitch, seed " << seed;
    EXPECT_LT(std::sqrt(P(0, 0)), 1.05 * floor_rad) << "roll, seed " << seed;
    // The error is that of the simulated bias over g (the base is still: the truth is the
    // trajectory's attitude), inside 3.5 of the claimed sigma.
    const auto& sol = filter.solution();
    EXPECT_LT(std::abs(wrap_deg(sol.attitude.pitch_rad / kDeg - s.trajectory.pitch_deg)) * kDeg,
              3.5 * std::sqrt(P(1, 1)))
        << "seed " << seed;
  }
}

TEST(FilterAligner, DataNoisierThanConfiguredRaiseTheSigmaWithTheResiduals) {
  // The data have twice the KVH 1750's noise, the filter is told the KVH 1750: the residuals
  // show a noise scale of about 4 (variance), and the heading sigma doubles. Before the re-runs
  // over the first minute kept the learnt scale, the first seconds counted as precise data
  // (sigma/RMS 0.55 at 30 s over 50 seeds; now 0.81).
  double worst_ratio = 0.0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const Scenario noisy = noise_mismatch(seed, 120.0, 2.0);
    FilterAligner filter(noisy.filter, EarthModel(noisy.lat_deg, noisy.height_m));
    const auto checks = run(noisy, filter, {30.0, 120.0});
    ASSERT_EQ(checks.size(), 2U);
    const Scenario matched = still(seed, 120.0);
    FilterAligner reference(matched.filter, EarthModel(matched.lat_deg, matched.height_m));
    const auto ref = run(matched, reference, {30.0, 120.0});
    ASSERT_EQ(ref.size(), 2U);
    EXPECT_GT(filter.status().gyro_noise_scale, 3.0) << "seed " << seed;
    EXPECT_LT(filter.status().gyro_noise_scale, 5.3) << "seed " << seed;
    for (std::size_t i = 0; i < 2; ++i) {
      const double grown = checks[i].heading_std_deg / ref[i].heading_std_deg;
      EXPECT_GT(grown, i == 0 ? 1.6 : 1.75) << "seed " << seed << " t " << checks[i].t_s;
      EXPECT_LT(grown, 2.3) << "seed " << seed << " t " << checks[i].t_s;
      worst_ratio =
          std::max(worst_ratio, std::abs(checks[i].heading_error_deg) / checks[i].heading_std_deg);
    }
  }
  EXPECT_LT(worst_ratio, 3.5);
}

TEST(FilterAligner, SwayingBaseAlignsWithinItsSigmaWhereTheStaticAlignerNeverAligns) {
  const Stats st = campaign(&sway, 8, 120.0);
  EXPECT_LT(st.rms_deg, 1.2);
  EXPECT_LT(st.worst_ratio, 3.5);
  const Scenario s = sway(3, 60.0);
  FilterAligner filter(s.filter, EarthModel(49.0, 0.0));
  estimator::StaticAligner triad(estimator::AlignerConfig{}, EarthModel(49.0, 0.0));
  static_cast<void>(run(s, filter, {}));
  static_cast<void>(run(s, triad, {}));
  EXPECT_EQ(filter.solution().state, AlignmentState::kAligned);
  EXPECT_EQ(filter.status().motion, BaseMotion::kSwaying);
  EXPECT_FALSE(filter.status().coarse_from_still);
  EXPECT_EQ(filter.status().restarts, 0U);
  EXPECT_NE(triad.solution().state, AlignmentState::kAligned);
}

TEST(FilterAligner, SwayAt100HzWithQuantisedIncrementsAlignsWithinItsSigma) {
  const Stats st = campaign(&sway_100hz_quantised, 6, 120.0);
  EXPECT_LT(st.rms_deg, 1.5);
  EXPECT_LT(st.worst_ratio, 3.5);
}

TEST(FilterAligner, TwoPositionNorthFindingCancelsAnUncalibratedGyroBias) {
  double sum = 0.0;
  const int seeds = 6;
  for (int seed = 1; seed <= seeds; ++seed) {
    const Scenario s = two_position(static_cast<std::uint64_t>(seed));
    FilterAligner filter(s.filter, EarthModel(s.lat_deg, 0.0));
    const auto checks = run(s, filter, {150.0, s.duration_s});
    ASSERT_EQ(checks.size(), 2U);
    // One position: the 1 deg/h bias is 5.8 deg of heading, and the sigma says so.
    EXPECT_GT(checks[0].heading_std_deg, 3.0);
    EXPECT_LT(std::abs(checks[1].heading_error_deg), 3.5 * checks[1].heading_std_deg);
    sum += checks[1].heading_error_deg * checks[1].heading_error_deg;
    // The horizontal biases are found: within 3 sigma of the truth, sigma <= 0.1 deg/h.
    const auto& status = filter.status();
    for (int axis = 0; axis < 2; ++axis) {
      const double b_deg_h = status.gyro_bias_rad_s[axis] / kRadPerDegH;
      const double sd_deg_h = status.gyro_bias_std_rad_s[axis] / kRadPerDegH;
      EXPECT_LE(sd_deg_h, 0.1) << "axis " << axis << " seed " << seed;
      EXPECT_LT(std::abs(b_deg_h - s.errors.gyro_bias_deg_h[static_cast<std::size_t>(axis)]),
                3.0 * sd_deg_h)
          << "axis " << axis << " seed " << seed;
    }
  }
  EXPECT_LT(std::sqrt(sum / seeds), 1.6 * floor_deg(300.0));
}

TEST(FilterAligner, ATiltChangeOfThirtyDegreesIsTrackedWithoutAHeadingOutsideThreeSigma) {
  for (std::uint64_t seed : {1U, 2U, 3U, 4U}) {
    const Scenario s = tilt_change(seed);
    FilterAligner filter(s.filter, EarthModel(49.0, 0.0));
    double worst = 0.0;
    run<FilterAligner>(
        s, filter, {}, [&](double, const FilterAligner& f, const hal::sim::TrajectoryModel& m) {
          const auto& sol = f.solution();
          if (!sol.attitude_valid) return;
          const double truth = m.at(static_cast<double>(sol.t_ns) * 1e-9).heading_deg;
          const double e = wrap_deg(sol.attitude.heading_rad / kDeg - truth);
          worst = std::max(worst, std::abs(e) / (sol.uncertainty.heading_std_rad / kDeg));
        });
    EXPECT_LT(worst, 3.0) << "seed " << seed;
    EXPECT_EQ(filter.status().restarts, 0U);
  }
}

TEST(FilterAligner, TurnsAfterAlignmentAreNavigatingWithAHeadingWithinItsGrowingSigma) {
  // 300 s still, then turns of up to 180 deg with a 1 deg roll sway, unaided.
  const Scenario s = maneuvers(3, 300.0, 240.0);
  FilterAligner filter(s.filter, EarthModel(49.0, 0.0));
  int navigating = 0;
  int without_heading = 0;
  double worst = 0.0;
  double sigma_at_start = 0.0;
  double sigma_max = 0.0;
  std::int64_t last_t_ns = -1;
  run<FilterAligner>(s, filter, {},
                     [&](double t_s, const FilterAligner& f, const hal::sim::TrajectoryModel& m) {
                       const auto& sol = f.solution();
                       if (t_s < 300.0 || sol.t_ns == last_t_ns) return;
                       last_t_ns = sol.t_ns;
                       if (!sol.attitude_valid || !estimator::is_aligned(sol.state))
                         ++without_heading;
                       if (sol.state == AlignmentState::kNavigating) ++navigating;
                       const double sigma_deg = sol.uncertainty.heading_std_rad / kDeg;
                       if (sigma_at_start == 0.0) sigma_at_start = sigma_deg;
                       sigma_max = std::max(sigma_max, sigma_deg);
                       const double truth = m.at(static_cast<double>(sol.t_ns) * 1e-9).heading_deg;
                       const double e = wrap_deg(sol.attitude.heading_rad / kDeg - truth);
                       worst = std::max(worst, std::abs(e) / sigma_deg);
                     });
  EXPECT_EQ(without_heading, 0);
  // Four turns of 15-30 s each, reported every 0.1 s while they last.
  EXPECT_GT(navigating, 4 * 150);
  EXPECT_EQ(filter.solution().state, AlignmentState::kAligned);
  EXPECT_LT(worst, 3.5);
  EXPECT_GE(sigma_max, sigma_at_start);
  EXPECT_EQ(filter.status().restarts, 0U);
}

// The same turns while the vehicle travels at 1 m/s with no DVL. A hold of its place would be
// wrong (it made a 0.3 deg heading error 4.5 deg with a 0.26 deg sigma before the travel check):
// the turn turns the velocity, the filter sees the speed after it and navigates free inertially.
TEST(FilterAligner, AVehicleTravellingWithoutADvlIsNotHeldToAPlace) {
  Scenario s = maneuvers(3, 120.0, 480.0, 0.05);
  s.rate_hz = 200.0;
  s.trajectory.speed_changes.push_back({125.0, 20.0, 1.0});
  FilterAligner filter(s.filter, EarthModel(49.0, 0.0));
  std::vector<double> times;
  for (double t = 120.0; t <= s.duration_s - 10.0; t += 30.0) times.push_back(t);
  const auto checks = run(s, filter, times);
  ASSERT_EQ(checks.size(), times.size());
  int navigating = 0;
  for (const Check& c : checks) {
    EXPECT_LT(std::abs(c.heading_error_deg), 3.0 * c.heading_std_deg) << c.t_s;
    // Free inertial for 8 min: the 0.05 deg/h bias and the ARW move it by hundredths.
    EXPECT_LT(std::abs(c.heading_error_deg - checks.front().heading_error_deg), 0.1) << c.t_s;
    navigating += c.state == AlignmentState::kNavigating ? 1 : 0;
  }
  EXPECT_GE(filter.status().travel_detections, 1U);
  EXPECT_GT(navigating, static_cast<int>(checks.size()) - 3);
}

estimator::ImuMeasurement still_sample(std::int64_t t_ns, double accel_scale = 1.0) {
  // A level IMU facing north at 49 deg: earth rate and gravity only.
  const EarthModel earth(49.0, 0.0);
  estimator::ImuMeasurement m;
  m.t_ns = t_ns;
  m.gyro_rad_s = earth.omega_ie_n_rad_s();
  m.accel_m_s2 = -earth.gravity_n_m_s2() * accel_scale;
  return m;
}

TEST(FilterAligner, ADataGapRestartsWithAReasonAndAlignsAgain) {
  FilterAligner filter(FilterConfig{}, EarthModel(49.0, 0.0));
  std::int64_t t = 0;
  for (int i = 0; i < 10000; ++i, t += 1000000) filter.add(still_sample(t));
  EXPECT_EQ(filter.solution().state, AlignmentState::kCollecting);
  EXPECT_TRUE(filter.solution().attitude_valid);
  t += 2'000'000'000;  // 2 s without data
  EXPECT_EQ(filter.add(still_sample(t)), AlignmentState::kFault);
  EXPECT_NE(filter.solution().fault_reason.find("data gap of 2.001 s"), std::string::npos)
      << filter.solution().fault_reason;
  EXPECT_EQ(filter.status().restarts, 1U);
  for (int i = 0; i < 31000; ++i) filter.add(still_sample(t += 1000000));
  EXPECT_EQ(filter.solution().state, AlignmentState::kAligned);
  EXPECT_TRUE(filter.solution().fault_reason.empty());
  EXPECT_NEAR(filter.solution().attitude.heading_rad, 0.0, 1e-4);
}

TEST(FilterAligner, AccelerationInTheWrongUnitIsAFaultThatNamesBothMagnitudes) {
  FilterAligner filter(FilterConfig{}, EarthModel(49.0, 0.0));
  std::int64_t t = 0;
  // Specific force in g instead of m/s^2.
  const double g = EarthModel(49.0, 0.0).gravity_m_s2();
  for (int i = 0; i < 2000; ++i, t += 1000000) filter.add(still_sample(t, 1.0 / g));
  EXPECT_EQ(filter.solution().state, AlignmentState::kFault);
  EXPECT_NE(filter.solution().fault_reason.find(
                "specific force 1 m/s^2 over 1 s differs from normal gravity 9.8"),
            std::string::npos)
      << filter.solution().fault_reason;
}

TEST(FilterAligner, InvalidAndNonFiniteSamplesAreCountedAndIgnored) {
  FilterAligner filter(FilterConfig{}, EarthModel(49.0, 0.0));
  std::int64_t t = 0;
  for (int i = 0; i < 6000; ++i, t += 1000000) {
    auto m = still_sample(t);
    if (i % 100 == 7) m.valid = false;
    if (i % 100 == 8) m.gyro_rad_s.x() = std::numeric_limits<double>::quiet_NaN();
    filter.add(m);
  }
  EXPECT_EQ(filter.solution().invalid_samples, 120U);
  EXPECT_EQ(filter.solution().samples_total, 6000U);
  EXPECT_TRUE(filter.solution().attitude_valid);
  EXPECT_NEAR(filter.solution().attitude.heading_rad, 0.0, 1e-4);
}

TEST(FilterAligner, RestartGoesBackToWaitingAndKeepsTheCounters) {
  FilterAligner filter(FilterConfig{}, EarthModel(49.0, 0.0));
  std::int64_t t = 0;
  for (int i = 0; i < 6000; ++i, t += 1000000) filter.add(still_sample(t));
  filter.restart();
  EXPECT_EQ(filter.solution().state, AlignmentState::kWaiting);
  EXPECT_FALSE(filter.solution().attitude_valid);
  EXPECT_EQ(filter.solution().samples_total, 6000U);
}

TEST(FilterAligner, AddDoesNotAllocateAfterConstruction) {
  const Scenario s = sway(2, 80.0);
  FilterAligner filter(s.filter, EarthModel(49.0, 0.0));
  hal::sim::IncrementGenerator gen(s.trajectory, 49.0, 0.0, 1000.0, s.errors);
  std::vector<estimator::ImuMeasurement> samples(80000);
  for (auto& m : samples) {
    const auto inc = gen.next();
    m.t_ns = std::llround(inc.t_s * 1e9);
    m.gyro_rad_s = inc.dtheta_rad * 1000.0;
    m.accel_m_s2 = inc.dv_m_s * 1000.0;
  }
  {  // the counter sees an allocation: a call of the global operator new (not elidable)
    estimator::testing::AllocationCounter probe;
    ::operator delete(::operator new(64));
    EXPECT_EQ(probe.count(), 1) << "the allocation counter does not count; the check below is void";
  }
  estimator::testing::AllocationCounter counter;
  for (const auto& m : samples) filter.add(m);
  EXPECT_EQ(counter.count(), 0);
  EXPECT_EQ(filter.solution().state, AlignmentState::kAligned);
}

struct BadField {
  const char* name;
  void (*mutate)(FilterConfig&);
};

class FilterConfigRejects : public ::testing::TestWithParam<BadField> {};

TEST_P(FilterConfigRejects, NamesTheFieldAndItsRange) {
  FilterConfig c;
  GetParam().mutate(c);
  try {
    const FilterAligner filter(c, EarthModel(49.0, 0.0));
    FAIL() << "accepted " << GetParam().name;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().name), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("outside"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Fields, FilterConfigRejects,
    ::testing::Values(
        BadField{"window_s", [](FilterConfig& c) { c.window_s = 0.5; }},
        BadField{"step_s", [](FilterConfig& c) { c.step_s = 0.2; }},
        BadField{"block_s", [](FilterConfig& c) { c.block_s = 0.001; }},
        BadField{"coarse_moving_s", [](FilterConfig& c) { c.coarse_moving_s = 2.0; }},
        BadField{"still_k_sigma", [](FilterConfig& c) { c.still_k_sigma = 1.0; }},
        BadField{"max_gap_s",
                 [](FilterConfig& c) { c.max_gap_s = std::numeric_limits<double>::quiet_NaN(); }},
        BadField{"gyro_bias_prior_rad_s", [](FilterConfig& c) { c.gyro_bias_prior_rad_s = -1.0; }},
        BadField{"noise.gyro_arw_rad_sqrt_s",
                 [](FilterConfig& c) { c.noise.gyro_arw_rad_sqrt_s = 0.0; }},
        BadField{"lever_arm_prior_m", [](FilterConfig& c) { c.lever_arm_prior_m = 1000.0; }},
        BadField{"position_hold_max_speed_m_s",
                 [](FilterConfig& c) { c.position_hold_max_speed_m_s = 0.0; }}),
    [](const ::testing::TestParamInfo<BadField>& param) {
      std::string name = param.param.name;
      for (char& ch : name) {
        if (ch == '.') ch = '_';
      }
      return name;
    });

}  // namespace
}  // namespace gyrocompass::moving_base

namespace gyrocompass::moving_base {
namespace {

TEST(Aligner, EitherMethodBehindOneInterfaceGivesItsOwnAnswer) {
  const Scenario s = still(5, 40.0);
  const EarthModel earth(49.0, 0.0);
  estimator::Aligner triad(estimator::AlignerConfig{}, earth);
  estimator::Aligner filter(s.filter, earth);
  EXPECT_EQ(triad.method(), estimator::AlignmentMethod::kTriad);
  EXPECT_EQ(filter.method(), estimator::AlignmentMethod::kFilter);
  EXPECT_EQ(triad.filter_status(), nullptr);
  ASSERT_NE(filter.filter_status(), nullptr);
  static_cast<void>(run(s, triad, {}));
  static_cast<void>(run(s, filter, {}));
  hal::sim::TrajectoryModel model(s.trajectory);
  for (const auto* a : {&triad, &filter}) {
    EXPECT_EQ(a->solution().state, AlignmentState::kAligned);
    const double e =
        wrap_deg(a->solution().attitude.heading_rad / kDeg - model.at(40.0).heading_deg);
    EXPECT_LT(std::abs(e), 4.0 * a->solution().uncertainty.heading_std_rad / kDeg);
  }
  filter.restart();
  EXPECT_EQ(filter.solution().state, AlignmentState::kWaiting);
}

TEST(Aligner, MethodNamesParseCaseInsensitivelyAndRoundTrip) {
  using estimator::AlignmentMethod;
  EXPECT_EQ(estimator::parse_alignment_method("Filter"), AlignmentMethod::kFilter);
  EXPECT_EQ(estimator::parse_alignment_method("TRIAD"), AlignmentMethod::kTriad);
  EXPECT_FALSE(estimator::parse_alignment_method("kalman").has_value());
  for (auto m : {AlignmentMethod::kTriad, AlignmentMethod::kFilter}) {
    EXPECT_EQ(estimator::parse_alignment_method(estimator::to_string(m)), m);
  }
}

}  // namespace
}  // namespace gyrocompass::moving_base
