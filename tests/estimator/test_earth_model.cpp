// EarthModel: normal gravity and earth rate from GeographicLib, checked against published values.

#include <gtest/gtest.h>

#include <GeographicLib/Geodesic.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "gyrocompass/estimator/earth_model.hpp"
#include "static_imu_sim.hpp"

namespace gyrocompass::estimator {
namespace {

using testing::kDeg;

struct SurfaceGravityCase {
  double latitude_deg;
  double expected_m_s2;  // WGS84 normal gravity on the ellipsoid (Somigliana)
};

class EarthModelSurfaceGravity : public ::testing::TestWithParam<SurfaceGravityCase> {};

TEST_P(EarthModelSurfaceGravity, GivenSurfacePositionThenGravityMatchesWgs84CheckValue) {
  // GIVEN a position on the ellipsoid
  const auto& c = GetParam();
  // WHEN the model is built
  const EarthModel earth(c.latitude_deg, 0.0);
  // THEN |g| is the published WGS84 value, pointing straight down (no north component at h = 0)
  EXPECT_NEAR(earth.gravity_m_s2(), c.expected_m_s2, 1e-9);
  EXPECT_NEAR(earth.gravity_n_m_s2().z(), c.expected_m_s2, 1e-9);
  EXPECT_NEAR(earth.gravity_n_m_s2().x(), 0.0, 1e-12);
  EXPECT_EQ(earth.gravity_n_m_s2().y(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Wgs84, EarthModelSurfaceGravity,
                         ::testing::Values(SurfaceGravityCase{0.0, 9.7803253359},
                                           SurfaceGravityCase{45.0, 9.8061977693},
                                           SurfaceGravityCase{-45.0, 9.8061977693},
                                           SurfaceGravityCase{90.0, 9.8321849379}));

TEST(EarthModel, GivenHeightThenGravityDecreasesByTheFreeAirGradient) {
  // GIVEN 49 deg N at the surface and 1000 m up
  const EarthModel surface(49.0, 0.0);
  const EarthModel high(49.0, 1000.0);
  // THEN gravity drops by about 3.09e-6 m/s^2 per metre, and a small north component appears
  EXPECT_NEAR(surface.gravity_m_s2() - high.gravity_m_s2(), 3.086e-3, 2e-5);
  EXPECT_GT(high.gravity_n_m_s2().z(), 0.0);
  EXPECT_NEAR(high.gravity_n_m_s2().norm(), high.gravity_m_s2(), 1e-15);
  EXPECT_LT(std::abs(high.gravity_n_m_s2().x()), 1e-4);
  EXPECT_NE(high.gravity_n_m_s2().x(), 0.0);
}

class EarthModelEarthRate : public ::testing::TestWithParam<double> {};

TEST_P(EarthModelEarthRate, GivenLatitudeThenEarthRateIsWgs84OmegaAlongTheEarthAxis) {
  const double lat_deg = GetParam();
  const EarthModel earth(lat_deg, 0.0);
  EXPECT_DOUBLE_EQ(earth.earth_rate_rad_s(), 7.292115e-5);
  const Eigen::Vector3d& w = earth.omega_ie_n_rad_s();
  EXPECT_NEAR(w.x(), 7.292115e-5 * std::cos(lat_deg * kDeg), 1e-18);
  EXPECT_EQ(w.y(), 0.0);
  EXPECT_NEAR(w.z(), -7.292115e-5 * std::sin(lat_deg * kDeg), 1e-18);  // up in the north
  EXPECT_NEAR(w.norm(), 7.292115e-5, 1e-18);
  EXPECT_DOUBLE_EQ(earth.latitude_deg(), lat_deg);
}

INSTANTIATE_TEST_SUITE_P(Latitudes, EarthModelEarthRate,
                         ::testing::Values(-90.0, -49.0, 0.0, 30.0, 49.0, 80.0, 90.0));

struct BadPosition {
  double latitude_deg;
  double height_m;
  const char* field;
  const char* range;
};

class EarthModelRejects : public ::testing::TestWithParam<BadPosition> {};

TEST_P(EarthModelRejects, GivenOutOfRangePositionThenThrowsNamingValueAndRange) {
  const auto& c = GetParam();
  try {
    const EarthModel earth(c.latitude_deg, c.height_m);
    FAIL() << "no exception for lat " << c.latitude_deg << " h " << c.height_m;
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(c.field), std::string::npos) << what;
    EXPECT_NE(what.find(c.range), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Positions, EarthModelRejects,
    ::testing::Values(BadPosition{90.5, 0.0, "latitude_deg = 90.5", "[-90, 90] deg"},
                      BadPosition{-91.0, 0.0, "latitude_deg = -91", "[-90, 90] deg"},
                      BadPosition{std::numeric_limits<double>::quiet_NaN(), 0.0, "latitude_deg",
                                  "[-90, 90] deg"},
                      BadPosition{49.0, -12500.0, "height_m = -12500", "[-12000, 20000] m"},
                      BadPosition{49.0, 1e6, "height_m = 1000000", "[-12000, 20000] m"}));

// Radii of curvature against GeographicLib's geodesics: a short step along the meridian is
// R_M dlat, along the parallel R_N cos(lat) dlon (independent of the closed forms used).
TEST(EarthModelRadii, GivenLatitudesThenRadiiMatchGeodesicDistancesOfSmallSteps) {
  const GeographicLib::Geodesic& geod = GeographicLib::Geodesic::WGS84();
  for (const double lat_deg : {0.0, 30.0, 49.0, -60.0, 80.0}) {
    const EarthModel earth(lat_deg, 0.0);
    const double step_deg = 1e-4;
    double north_m = 0.0;
    geod.Inverse(lat_deg - step_deg / 2, 0.0, lat_deg + step_deg / 2, 0.0, north_m);
    double east_m = 0.0;
    geod.Inverse(lat_deg, 0.0, lat_deg, step_deg, east_m);
    EXPECT_NEAR(earth.meridian_radius_m(), north_m / (step_deg * kDeg), 1.0) << lat_deg;
    EXPECT_NEAR(earth.prime_vertical_radius_m() * std::cos(lat_deg * kDeg),
                east_m / (step_deg * kDeg), 1.0)
        << lat_deg;
  }
}

TEST(EarthModelRadii, GivenNorthAndEastSpeedThenTransportRateTurnsTheLocalFrame) {
  // 1 m/s north tilts the frame about east (-v_N / R_M); 1 m/s east about north and, by
  // tan(lat), about down.
  const EarthModel earth(49.0, 0.0);
  const Eigen::Vector3d north = earth.transport_rate_n_rad_s({1.0, 0.0, 0.0});
  EXPECT_NEAR(north.x(), 0.0, 1e-15);
  EXPECT_NEAR(north.y(), -1.0 / earth.meridian_radius_m(), 1e-15);
  EXPECT_NEAR(north.z(), 0.0, 1e-15);
  const Eigen::Vector3d east = earth.transport_rate_n_rad_s({0.0, 1.0, 0.0});
  EXPECT_NEAR(east.x(), 1.0 / earth.prime_vertical_radius_m(), 1e-15);
  EXPECT_NEAR(east.z(), -std::tan(49.0 * kDeg) / earth.prime_vertical_radius_m(), 1e-15);
  // A height raises both radii by itself.
  const EarthModel high(49.0, 1000.0);
  EXPECT_NEAR(high.meridian_radius_m() - earth.meridian_radius_m(), 1000.0, 1e-6);
  EXPECT_NEAR(high.prime_vertical_radius_m() - earth.prime_vertical_radius_m(), 1000.0, 1e-6);
}

}  // namespace
}  // namespace gyrocompass::estimator
