// Bearing ground truth and the paper's campaign evaluation (Eq. 9-10, differences of bearings):
// azimuths against Karney's published geodesic test set and against GeographicLib called here,
// the tube heading of known attitudes, and the tube misalignment dropping out of the pair
// deviations.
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

// Karney's published geodesic test set (GeodTest.dat, WGS84; the 20 cases GeographicLib's own
// geodtest checks with, typed in: lat1, lon1, azi1, lat2, lon2, azi2 in degrees, s12 in m):
// independent of the GeographicLib call the code makes. Karney's accuracy claim is 1e-13 deg and
// 1e-8 m; checked here to 1e-11 deg and 1e-6 m.
struct GeodTestCase {
  double lat1, lon1, azi1, lat2, lon2, azi2, s12;
};
constexpr GeodTestCase kGeodTest[] = {
    {35.60777, -139.44815, 111.098748429560326, -11.17491, -69.95921, 129.289270889708762,
     8935244.5604818305},
    {55.52454, 106.05087, 22.020059880982801, 77.03196, 197.18234, 109.112041110671519,
     4105086.1713924406},
    {-21.97856, 142.59065, -32.44456876433189, 41.84138, 98.56635, -41.84359951440466,
     8394328.894657671},
    {-66.99028, 112.2363, 173.73491240878403, -12.70631, 285.90344, 2.512956620913668,
     11150344.2312080241},
    {-17.42761, 173.34268, -159.033557661192928, -15.84784, 5.93557, -20.787484651536988,
     16076603.1631180673},
    {32.84994, 48.28919, 150.492927788121982, -56.28556, 202.29132, 48.113449399816759,
     16727068.9438164461},
    {6.96833, 52.74123, 92.581585386317712, -7.39675, 206.17291, 90.721692165923907,
     17102477.2496958388},
    {-50.56724, -16.30485, -105.439679907590164, -33.56571, -94.97412, -47.348547835650331,
     6455670.5118668696},
    {-58.93002, -8.90775, 140.965397902500679, -8.91104, 133.13503, 19.255429433416599,
     11756066.0219864627},
    {-68.82867, -74.28391, 93.774347763114881, -50.63005, -8.36685, 34.65564085411343,
     3956936.926063544},
    {-10.62672, -32.0898, -86.426713286747751, 5.883, -134.31681, -80.473780971034875,
     11470869.3864563009},
    {-21.76221, 166.90563, 29.319421206936428, 48.72884, 213.97627, 43.508671946410168,
     9098627.3986554915},
    {-19.79938, -174.47484, 71.167275780171533, -11.99349, -154.35109, 65.589099775199228,
     2319004.8601169389},
    {-11.95887, -116.94513, 92.712619830452549, 4.57352, 7.16501, 78.64960934409585,
     13834722.5801401374},
    {-87.85331, 85.66836, -65.120313040242748, 66.48646, 16.09921, -4.888658719272296,
     17286615.3147144645},
    {1.74708, 128.32011, -101.584843631173858, -11.16617, 11.87109, -86.325793296437476,
     12942901.1241347408},
    {-25.72959, -144.90758, -153.647468693117198, -57.70581, -269.17879, -48.343983158876487,
     9413446.7452453107},
    {-41.22777, 122.32875, 14.285113402275739, -7.57291, 130.37946, 10.805303085187369,
     3812686.035106021},
    {11.01307, 138.25278, 79.43682622782374, 6.62726, 247.05981, 103.708090215522657,
     11911190.819018408},
    {-29.47124, 95.14681, -163.779130441688382, -27.46601, -69.15955, -15.909335945554969,
     13487015.8381145492},
};

TEST(LandmarkBearing, MatchesKarneysPublishedGeodesicTestSet) {
  for (const GeodTestCase& c : kGeodTest) {
    // WHEN the ground truth of an observer at point 1 and a landmark at point 2 is computed
    const LandmarkBearing b = landmark_bearing({c.lat1, c.lon1}, {c.lat2, c.lon2});
    // THEN its azimuth is the published azi1 (wrapped to [0, 360) deg) and its distance s12
    const double expected_deg = c.azi1 < 0.0 ? c.azi1 + 360.0 : c.azi1;
    EXPECT_NEAR(b.azimuth_rad / kDeg, expected_deg, 1e-11) << c.lat1 << " " << c.lon1;
    EXPECT_NEAR(b.distance_m, c.s12, 1e-6) << c.lat1 << " " << c.lon1;
    // AND from the landmark back to the observer: the published azi2 reversed (azi2 + 180)
    const LandmarkBearing back = landmark_bearing({c.lat2, c.lon2}, {c.lat1, c.lon1});
    EXPECT_NEAR(back.azimuth_rad / kDeg, std::fmod(c.azi2 + 180.0 + 360.0, 360.0), 1e-11)
        << c.lat2 << " " << c.lon2;
    EXPECT_NEAR(back.distance_m, c.s12, 1e-6);
  }
  // AND GeographicLib's documented JFK -> CDG case (GeodSolve0): 53.47022 deg, 5853226 m
  const LandmarkBearing jfk = landmark_bearing({40.6, -73.8}, {49.01666667, 2.55});
  EXPECT_NEAR(jfk.azimuth_rad / kDeg, 53.47022, 0.5e-5);
  EXPECT_NEAR(jfk.distance_m, 5853226.0, 0.5);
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
