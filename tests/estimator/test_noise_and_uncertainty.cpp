// NoiseModel unit conversions and the predicted uncertainty of a static alignment.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <tuple>

#include "gyrocompass/estimator/alignment/heading_uncertainty.hpp"
#include "gyrocompass/estimator/earth_model.hpp"
#include "gyrocompass/estimator/noise_model.hpp"
#include "static_imu_sim.hpp"

namespace gyrocompass::estimator {
namespace {

using testing::kDeg;
using testing::kPi;

constexpr double kOmega = 7.292115e-5;                     // WGS84 earth rate [rad/s]
const double kG49 = EarthModel(49.0, 0.0).gravity_m_s2();  // normal gravity [m/s^2]

TEST(NoiseModel, GivenKvh1750DatasheetThenSiDensitiesFollowFromTheUnitDefinitions) {
  const NoiseModel n = NoiseModel::kvh1750();
  // 0.012 deg/sqrt(h) = 0.012 * (pi/180) rad / 60 sqrt(s)
  EXPECT_NEAR(n.gyro_arw_rad_sqrt_s, 0.012 * kPi / 180.0 / 60.0, 1e-18);
  EXPECT_NEAR(n.gyro_arw_rad_sqrt_s, 3.4907e-6, 1e-10);
  // 0.12 mg/sqrt(Hz) with g0 = 9.80665 m/s^2 by definition of the unit
  EXPECT_NEAR(n.accel_vrw_m_s_sqrt_s, 0.12e-3 * testing::kStandardGravity, 1e-15);
  const NoiseModel twice = NoiseModel::from_datasheet(0.024, 0.24);
  EXPECT_NEAR(twice.gyro_arw_rad_sqrt_s, 2.0 * n.gyro_arw_rad_sqrt_s, 1e-18);
  EXPECT_NEAR(twice.accel_vrw_m_s_sqrt_s, 2.0 * n.accel_vrw_m_s_sqrt_s, 1e-15);
}

TEST(PredictUncertainty, GivenKvh1750At49DegThenTheNoiseFloorIs076DegAt30sAnd024DegAt300s) {
  const NoiseModel n = NoiseModel::kvh1750();
  const AttitudeUncertainty u30 = predict_uncertainty(n, 30.0, 49.0 * kDeg, kG49, kOmega);
  const AttitudeUncertainty u300 = predict_uncertainty(n, 300.0, 49.0 * kDeg, kG49, kOmega);
  EXPECT_NEAR(u30.heading_std_rad / kDeg, 0.763, 0.001);
  EXPECT_NEAR(u300.heading_std_rad / kDeg, 0.241, 0.001);
  // tilt: 1.18e-3 / (sqrt(30) * g) = 2.19e-5 rad = 0.0013 deg
  EXPECT_NEAR(u30.roll_std_rad, 1.1768e-3 / (std::sqrt(30.0) * kG49), 1e-9);
  EXPECT_EQ(u30.roll_std_rad, u30.pitch_std_rad);
}

class PredictUncertaintyFormula : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(PredictUncertaintyFormula, GivenAveragingTimeAndLatitudeThenSigmaFollowsTheWhiteNoiseModel) {
  // GIVEN an averaging time and a latitude
  const auto [t_s, lat_deg] = GetParam();
  const NoiseModel n = NoiseModel::from_datasheet(0.05, 0.3);  // not the default, on purpose
  const double lat = lat_deg * kDeg;
  // WHEN the uncertainty is predicted
  const AttitudeUncertainty u = predict_uncertainty(n, t_s, lat, kG49, kOmega);
  // THEN it equals the formula written out here independently
  const double tilt = n.accel_vrw_m_s_sqrt_s / std::sqrt(t_s) / kG49;
  const double gyro_term = n.gyro_arw_rad_sqrt_s / std::sqrt(t_s) / (kOmega * std::cos(lat));
  const double heading = std::sqrt(gyro_term * gyro_term + std::pow(tilt * std::tan(lat), 2));
  EXPECT_NEAR(u.roll_std_rad, tilt, 1e-15);
  EXPECT_NEAR(u.pitch_std_rad, tilt, 1e-15);
  EXPECT_NEAR(u.heading_std_rad, std::min(heading, kPi), 1e-12 * heading);
  // AND the covariance is the diagonal of the variances (tilt-heading correlation neglected)
  EXPECT_DOUBLE_EQ(u.covariance_rpy_rad2(0, 0), u.roll_std_rad * u.roll_std_rad);
  EXPECT_DOUBLE_EQ(u.covariance_rpy_rad2(1, 1), u.pitch_std_rad * u.pitch_std_rad);
  EXPECT_DOUBLE_EQ(u.covariance_rpy_rad2(2, 2), u.heading_std_rad * u.heading_std_rad);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (i != j) {
        EXPECT_EQ(u.covariance_rpy_rad2(i, j), 0.0);
      }
    }
  }
  // AND quadrupling the averaging time halves every sigma
  const AttitudeUncertainty u4 = predict_uncertainty(n, 4.0 * t_s, lat, kG49, kOmega);
  EXPECT_NEAR(u4.roll_std_rad, 0.5 * u.roll_std_rad, 1e-15);
  if (u.heading_std_rad < kPi) {
    EXPECT_NEAR(u4.heading_std_rad, 0.5 * u.heading_std_rad, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Grid, PredictUncertaintyFormula,
                         ::testing::Combine(::testing::Values(0.1, 1.0, 30.0, 300.0, 3600.0),
                                            ::testing::Values(-80.0, -49.0, 0.0, 49.0, 80.0)));

TEST(PredictUncertainty, GivenNoInformationThenSigmasAreCapped) {
  const NoiseModel n = NoiseModel::kvh1750();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // zero averaging time, the pole, a NaN latitude, a vanishing earth rate
  for (const auto& u : {predict_uncertainty(n, 0.0, 49.0 * kDeg, kG49, kOmega),
                        predict_uncertainty(n, -1.0, 49.0 * kDeg, kG49, kOmega),
                        predict_uncertainty(n, 30.0, nan, kG49, kOmega),
                        predict_uncertainty(n, 30.0, 49.0 * kDeg, kG49, 0.0)}) {
    EXPECT_EQ(u.heading_std_rad, kPi);
    EXPECT_EQ(u.roll_std_rad, kPi / 2.0);
    EXPECT_EQ(u.covariance_rpy_rad2(2, 2), kPi * kPi);
  }
  const AttitudeUncertainty pole = predict_uncertainty(n, 30.0, 90.0 * kDeg, kG49, kOmega);
  EXPECT_EQ(pole.heading_std_rad, kPi);
  EXPECT_LT(pole.roll_std_rad, 1e-4);  // levelling still works at the pole
  // a huge MEMS-class ARW for 1 s at 80 deg: heading sigma would exceed pi
  const AttitudeUncertainty mems =
      predict_uncertainty(NoiseModel::from_datasheet(500.0, 0.1), 1.0, 80.0 * kDeg, kG49, kOmega);
  EXPECT_EQ(mems.heading_std_rad, kPi);
}

}  // namespace
}  // namespace gyrocompass::estimator
