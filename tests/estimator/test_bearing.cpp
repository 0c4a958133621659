// Bearing ground truth and the paper's campaign evaluation (Eq. 9-10, differences of bearings):
// azimuths against GeographicLib called here, the tube heading of known attitudes, and the
// tube misalignment dropping out of the pair deviations.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <GeographicLib/Geodesic.hpp>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "gyrocompass/estimator/bearing/bearing.hpp"

namespace gyrocompass::estimator {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Matrix3d zyx(double heading_deg, double pitch_deg, double roll_deg) {
  return (Eigen::AngleAxisd(heading_deg * kDeg, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_deg * kDeg, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_deg * kDeg, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

TEST(LandmarkBearing, EqualsGeographicLibInverseAzimuth) {
  // GIVEN observers and landmarks around the world, near and far, across the antimeridian
  struct Case {
    double lat1, lon1, lat2, lon2;
  };
  for (const Case c :
       {Case{49.0130, 8.4040, 49.0931, 8.4561}, Case{49.0130, 8.4040, 48.9500, 8.3000},
        Case{-33.86, 151.21, -33.80, 151.30}, Case{10.0, 179.9, 10.1, -179.9},
        Case{60.0, 0.0, 60.0, 0.001}, Case{0.0, 0.0, -1e-3, 0.0}}) {
    double s12 = 0.0;
    double azi1 = 0.0;
    double azi2 = 0.0;
    GeographicLib::Geodesic::WGS84().Inverse(c.lat1, c.lon1, c.lat2, c.lon2, s12, azi1, azi2);
    // WHEN the ground truth is computed
    const LandmarkBearing b = landmark_bearing({c.lat1, c.lon1}, {c.lat2, c.lon2});
    // THEN it is GeographicLib's azimuth at the observer, in [0, 2 pi), and its distance
    const double expected = std::fmod(azi1 + 360.0, 360.0) * kDeg;
    EXPECT_NEAR(b.azimuth_rad, expected, 1e-12) << c.lat1 << " " << c.lon1;
    EXPECT_GE(b.azimuth_rad, 0.0);
    EXPECT_LT(b.azimuth_rad, 2.0 * std::numbers::pi);
    EXPECT_NEAR(b.distance_m, s12, 1e-6);
  }
  // AND the textbook cases: north along a meridian, east along the equator
  EXPECT_NEAR(landmark_bearing({49.0, 8.0}, {49.1, 8.0}).azimuth_rad, 0.0, 1e-12);
  EXPECT_NEAR(landmark_bearing({0.0, 8.0}, {0.0, 8.1}).azimuth_rad, 90.0 * kDeg, 1e-12);
  EXPECT_NEAR(landmark_bearing({0.0, 8.0}, {-0.1, 8.0}).azimuth_rad, 180.0 * kDeg, 1e-12);
}

TEST(LandmarkBearing, BadPointsThrow) {
  EXPECT_THROW((void)landmark_bearing({91.0, 0.0}, {0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW((void)landmark_bearing({0.0, std::nan("")}, {0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW((void)landmark_bearing({10.0, 20.0}, {10.0, 20.0}), std::invalid_argument);
}

TEST(TubeHeading, IsTheHeadingOfTheTubeAxisInNed) {
  // GIVEN the tube along body x: beta is the IMU heading whatever the pitch and roll
  for (const double h : {0.0, 45.0, 181.0, 359.5}) {
    for (const double p : {-30.0, 0.0, 20.0}) {
      for (const double r : {-170.0, 0.0, 10.0}) {
        EXPECT_NEAR(
            std::remainder(tube_heading_rad(zyx(h, p, r), Eigen::Matrix3d::Identity()) - h * kDeg,
                           2 * std::numbers::pi),
            0.0, 1e-12);
      }
    }
  }
  // AND a tube yawed by delta in the body, on a level IMU, points delta further clockwise
  const Eigen::Matrix3d R_bt = zyx(2.5, 0, 0);
  EXPECT_NEAR(tube_heading_rad(zyx(100, 0, 0), R_bt), 102.5 * kDeg, 1e-12);
  // AND a tube along body y (mounted sideways) points 90 deg right of the heading
  EXPECT_NEAR(tube_heading_rad(zyx(300, 0, 0), zyx(90, 0, 0)), 30.0 * kDeg, 1e-12);
}

TEST(BearingEvaluation, TubeMisalignmentDropsOutOfThePairDeviations) {
  // GIVEN 5 landmarks x 3 bearings with heading errors e_i, measured = truth + delta + e_i,
  // truths straddling north (359 deg vs 1 deg)
  std::mt19937_64 rng(1);
  std::normal_distribution<double> error(0.0, 0.8 * kDeg);
  const double truths_deg[] = {359.0, 1.0, 120.0, 200.0, 290.0};
  std::vector<BearingObservation> base;
  for (int l = 0; l < 5; ++l) {
    for (int k = 0; k < 3; ++k) {
      base.push_back(
          {"rec", std::string(1, static_cast<char>('A' + l)), 0.0, truths_deg[l] * kDeg});
    }
  }
  std::vector<double> e(base.size());
  for (auto& v : e) v = error(rng);
  BearingEvaluation reference;
  for (const double delta_deg : {0.0, 3.0, -170.0}) {
    std::vector<BearingObservation> obs = base;
    for (std::size_t i = 0; i < obs.size(); ++i) {
      obs[i].measured_rad = std::fmod(
          obs[i].truth_rad + delta_deg * kDeg + e[i] + 4 * std::numbers::pi, 2 * std::numbers::pi);
    }
    // WHEN evaluated
    const BearingEvaluation ev = evaluate_bearings(obs);
    // THEN the pairs are all pairs across landmarks: 15 * 14 / 2 - 5 * 3 = 90
    ASSERT_EQ(ev.pairs.size(), 90u);
    // AND each deviation is e_j - e_i, whatever the misalignment delta
    for (const BearingPair& p : ev.pairs) {
      EXPECT_NEAR(p.deviation_rad, e[p.second] - e[p.first], 1e-9);
    }
    if (delta_deg == 0.0) reference = ev;
    EXPECT_NEAR(ev.mean_abs_deviation_rad, reference.mean_abs_deviation_rad, 1e-9);
    // AND the offset is delta plus the mean error; the residuals are the centred errors
    EXPECT_NEAR(std::remainder(ev.offset_rad - delta_deg * kDeg, 2 * std::numbers::pi), 0.0,
                0.5 * kDeg);
    EXPECT_NEAR(ev.residual_rms_rad, reference.residual_rms_rad, 1e-9);
  }
  // AND the mean absolute pair deviation of errors with sigma s is about 2 s / sqrt(pi)
  EXPECT_NEAR(reference.mean_abs_deviation_rad / (0.8 * kDeg), 2.0 / std::sqrt(std::numbers::pi),
              0.35);
}

TEST(BearingEvaluation, OneLandmarkGivesNoPairs) {
  const std::vector<BearingObservation> obs{{"a", "X", 0.1, 0.0}, {"b", "X", 0.2, 0.0}};
  const BearingEvaluation ev = evaluate_bearings(obs);
  EXPECT_TRUE(ev.pairs.empty());
  EXPECT_EQ(ev.mean_abs_deviation_rad, 0.0);
  EXPECT_NEAR(ev.offset_rad, 0.15, 1e-9);
}

}  // namespace
}  // namespace gyrocompass::estimator
