// The still-base floor from the simulated noise realisation (issue 14, item 2), not from the
// estimator's formula: the gyro noise the simulator actually drew, averaged over the window and
// projected onto east, turns the measured earth-rate vector by east_noise / (Omega cos(lat)),
// and that is the heading error a still alignment must make. The noise is the difference of the
// generator's noisy increments and its exact ones (IncrementGenerator::exact), so the truth
// comes from the simulator's integral of the trajectory and GeographicLib's earth rate, never
// from the estimator's uncertainty model.

#include <gtest/gtest.h>

#include <GeographicLib/Constants.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "scenarios.hpp"

namespace gyrocompass::moving_base {
namespace {

constexpr double kWindow_s = 30.0;
constexpr int kSeeds = 40;

/// The realised gyro noise of every sample of `s` [rad per sample interval], body axes.
std::vector<Eigen::Vector3d> realised_gyro_noise(const Scenario& s) {
  hal::sim::IncrementGenerator gen(s.trajectory, s.lat_deg, s.height_m, s.rate_hz, s.errors);
  const auto n = static_cast<std::uint64_t>(std::llround(s.duration_s * s.rate_hz));
  std::vector<Eigen::Vector3d> noise;
  noise.reserve(n);
  for (std::uint64_t i = 0; i < n; ++i) {
    const hal::sim::ImuIncrement exact = gen.exact(i);
    noise.push_back(gen.next().dtheta_rad - exact.dtheta_rad);
  }
  return noise;
}

/// Heading error [deg] implied by the noise of samples [first, first + count) of `s`.
double realised_heading_error_deg(const Scenario& s, const std::vector<Eigen::Vector3d>& noise,
                                  std::size_t first, std::size_t count) {
  Eigen::Vector3d sum_rad = Eigen::Vector3d::Zero();
  for (std::size_t i = first; i < first + count; ++i) sum_rad += noise[i];
  const Eigen::Matrix3d C_nb = hal::sim::TrajectoryModel(s.trajectory).at(0.0).R_nb;  // still
  const Eigen::Vector3d noise_n_rad_s = C_nb * sum_rad / (static_cast<double>(count) / s.rate_hz);
  const double horizontal_earth_rate_rad_s =
      GeographicLib::Constants::WGS84_omega() * std::cos(s.lat_deg * kDeg);
  // The horizontal rate the IMU measured is (Omega cos(lat) + north noise, east noise): the
  // estimated north turns towards east by its angle, and the heading, measured from north,
  // comes out smaller by it.
  return -std::atan2(noise_n_rad_s.y(), horizontal_earth_rate_rad_s + noise_n_rad_s.x()) / kDeg;
}

struct Errors {
  std::vector<double> realised_deg, triad_deg, filter_deg;
  double triad_sigma_deg = 0.0;
};

const Errors& errors() {
  static const Errors e = [] {
    Errors out;
    for (int seed = 1; seed <= kSeeds; ++seed) {
      Scenario s = still(static_cast<std::uint64_t>(seed), kWindow_s);
      s.errors.gyro_bias_deg_h = {0.0, 0.0, 0.0};  // the noise alone
      s.errors.accel_bias_mg = {0.0, 0.0, 0.0};
      const std::vector<Eigen::Vector3d> noise = realised_gyro_noise(s);
      estimator::StaticAligner triad(estimator::AlignerConfig{},
                                     estimator::EarthModel(s.lat_deg, s.height_m));
      const Check t = run(s, triad, {kWindow_s}).front();
      out.triad_deg.push_back(t.heading_error_deg);
      out.triad_sigma_deg += t.heading_std_deg / kSeeds;
      // The samples the triad's window holds: the last `samples` up to its last closed block
      // (sample i ends at (i + 1) / rate).
      const auto& sol = triad.solution();
      const auto last = static_cast<std::size_t>(
          std::llround(static_cast<double>(sol.t_ns) * 1e-9 * s.rate_hz) - 1);
      out.realised_deg.push_back(
          realised_heading_error_deg(s, noise, last + 1 - sol.samples, sol.samples));
      estimator::FilterAligner filter(s.filter, estimator::EarthModel(s.lat_deg, s.height_m));
      out.filter_deg.push_back(run(s, filter, {kWindow_s}).front().heading_error_deg);
    }
    return out;
  }();
  return e;
}

double rms(const std::vector<double>& v) {
  double sum = 0.0;
  for (const double x : v) sum += x * x;
  return std::sqrt(sum / static_cast<double>(v.size()));
}

TEST(RealisedFloor, TheTriadHeadingErrorIsTheOneTheDrawnNoiseImplies) {
  const Errors& e = errors();
  for (int i = 0; i < kSeeds; ++i) {
    // The accelerometer noise tilts the solution by ~2e-5 rad, worth ~0.002 deg of heading;
    // one 0.1 s block more or less in the window would be worth ~0.04 deg.
    EXPECT_NEAR(e.triad_deg[i], e.realised_deg[i], 0.005) << "seed " << i + 1;
  }
}

TEST(RealisedFloor, StillAlignmentsMeetTheFloorOfTheirOwnData) {
  const Errors& e = errors();
  const double floor_deg = rms(e.realised_deg);
  std::printf(
      "realised floor %.3f deg (formula 0.763), triad RMS %.3f, filter RMS %.3f, "
      "triad sigma %.3f (%d seeds, 30 s)\n",
      floor_deg, rms(e.triad_deg), rms(e.filter_deg), e.triad_sigma_deg, kSeeds);
  // The draw of 40 seeds is about 11 % from the formula's 0.763 deg either way (1 sigma).
  EXPECT_GT(floor_deg, 0.5);
  EXPECT_LT(floor_deg, 1.0);
  EXPECT_LE(rms(e.triad_deg), 1.1 * floor_deg);
  EXPECT_LE(rms(e.filter_deg), 1.1 * floor_deg);
  // The sigma, which the estimator computes from its configured noise, against the noise drawn.
  EXPECT_GT(e.triad_sigma_deg / floor_deg, 0.8);
  EXPECT_LT(e.triad_sigma_deg / floor_deg, 1.2);
}

TEST(RealisedFloor, TheFilterErrorFollowsTheDrawnNoise) {
  const Errors& e = errors();
  double num = 0.0;
  double den_r = 0.0;
  double den_f = 0.0;
  for (int i = 0; i < kSeeds; ++i) {
    num += e.realised_deg[i] * e.filter_deg[i];
    den_r += e.realised_deg[i] * e.realised_deg[i];
    den_f += e.filter_deg[i] * e.filter_deg[i];
  }
  // The filter weighs the same data differently (bias states, its own blocks), but its error is
  // that noise's: correlation over the seeds.
  EXPECT_GT(num / std::sqrt(den_r * den_f), 0.9);
}

}  // namespace
}  // namespace gyrocompass::moving_base
