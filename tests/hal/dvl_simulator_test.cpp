// The DVL model: geometry (mount, misalignment, lever arm), noise, scale, dropouts, outliers and
// the CSV, all on fixed seeds.
#include "gyrocompass/hal/sim/dvl_simulator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "gyrocompass/hal/source_error.hpp"
#include "temp_dir.hpp"

namespace gyrocompass::hal::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kLat = 49.0;

/// 1 m/s survey legs with 180 deg turns every 200 s, roll sway.
Trajectory legs() {
  Trajectory t;
  t.heading_deg = 10.0;
  t.speed_m_s = 1.0;
  t.roll = {1.0, 8.0, 0.0};
  for (double start = 200.0; start < 2000.0; start += 200.0)
    t.maneuvers.push_back({start, 20.0, 180.0, 0.0, 0.0});
  return t;
}

DvlModel quiet() {
  DvlModel d;
  d.noise_m_s = 0.0;
  return d;
}

TEST(DvlSimulator, ErrorFreeVelocityIsTheBodyVelocityThroughTheMountAndLeverArm) {
  Trajectory t;
  t.heading_deg = 0.0;
  t.speed_m_s = 2.0;
  t.maneuvers.push_back({0.0, 20.0, 90.0, 0.0, 0.0});  // turning at t = 10 s
  DvlModel d = quiet();
  d.lever_arm_b_m = {1.0, 0.0, 0.5};
  d.mount_rpy_deg = {0.0, 0.0, 45.0};
  const TrajectoryModel model(t);
  const DvlSimulator dvl(model, kLat, 0.0, d, 1);
  const TrajectoryModel::State s = model.at(10.0);
  // Surge 2 m/s along x plus omega_z x lever arm (transport rate: < 1e-6 m/s here).
  const double r = s.omega_nb_b_rad_s.z();
  const Eigen::Vector3d v_b(2.0, r * 1.0, 0.0);
  const Eigen::Matrix3d R_bd =
      Eigen::AngleAxisd(45.0 * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT((dvl.true_velocity_d_m_s(10.0) - R_bd.transpose() * v_b).norm(), 1e-6);
}

TEST(DvlSimulator, MisalignmentTurnsTheMeasuredVelocity) {
  Trajectory t;
  t.speed_m_s = 1.0;
  DvlModel d = quiet();
  d.misalignment_deg = {0.0, 0.0, 1.0};
  DvlSimulator dvl(TrajectoryModel(t), kLat, 0.0, d, 1);
  const DvlSample s = dvl.next();
  EXPECT_NEAR(s.velocity_d_m_s.x(), std::cos(1.0 * kDeg), 1e-12);
  EXPECT_NEAR(s.velocity_d_m_s.y(), -std::sin(1.0 * kDeg), 1e-12);
}

TEST(DvlSimulator, ScaleErrorScalesEveryAxis) {
  DvlModel d = quiet();
  d.scale_error = 0.002;
  DvlSimulator dvl(TrajectoryModel(legs()), kLat, 0.0, d, 1);
  for (int k = 0; k < 2000; ++k) {
    const DvlSample s = dvl.next();
    ASSERT_TRUE(s.valid);
    EXPECT_LT((s.velocity_d_m_s - 1.002 * s.true_velocity_d_m_s).norm(), 1e-12);
  }
}

TEST(DvlSimulator, NoiseSigmaMatchesTheConfiguration) {
  DvlModel d;  // 1 cm/s default
  DvlSimulator dvl(TrajectoryModel(legs()), kLat, 0.0, d, 7);
  const int n = 10000;  // 2000 s at 5 Hz
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum2 = Eigen::Vector3d::Zero();
  for (int k = 0; k < n; ++k) {
    const DvlSample s = dvl.next();
    ASSERT_TRUE(s.valid);
    EXPECT_EQ(s.sigma_m_s, 0.01);
    const Eigen::Vector3d e = s.velocity_d_m_s - s.true_velocity_d_m_s;
    sum += e;
    sum2 += e.cwiseProduct(e);
  }
  for (int axis = 0; axis < 3; ++axis) {
    const double mean = sum[axis] / n;
    const double sigma = std::sqrt(sum2[axis] / n - mean * mean);
    EXPECT_NEAR(sigma, 0.01, 0.0004) << "axis " << axis;  // 0.7 % standard error
    EXPECT_NEAR(mean, 0.0, 0.0005) << "axis " << axis;
  }
}

TEST(DvlSimulator, ScheduledDropoutsInvalidateExactlyTheirWindow) {
  DvlModel d;
  d.dropouts = {{100.0, 30.0}, {500.0, 10.0}};
  DvlSimulator dvl(TrajectoryModel(legs()), kLat, 0.0, d, 3);
  int invalid = 0;
  for (int k = 0; k < 5000; ++k) {
    const DvlSample s = dvl.next();
    const bool inside = (s.t_s >= 100.0 && s.t_s < 130.0) || (s.t_s >= 500.0 && s.t_s < 510.0);
    EXPECT_EQ(s.valid, !inside) << "t = " << s.t_s;
    if (!s.valid) {
      ++invalid;
      EXPECT_TRUE(std::isnan(s.velocity_d_m_s.x()));
    }
  }
  EXPECT_EQ(invalid, 150 + 50);
}

TEST(DvlSimulator, RandomDropoutAndOutlierCountsMatchTheConfiguration) {
  DvlModel d;
  d.dropout_probability = 0.05;
  d.outlier_fraction = 0.01;
  d.outlier_size_m_s = 0.5;
  DvlSimulator dvl(TrajectoryModel(legs()), kLat, 0.0, d, 11);
  const int n = 20000;
  int dropped = 0;
  int outliers = 0;
  int large_errors = 0;
  for (int k = 0; k < n; ++k) {
    const DvlSample s = dvl.next();
    if (!s.valid) {
      ++dropped;
      continue;
    }
    const double error = (s.velocity_d_m_s - s.true_velocity_d_m_s).norm();
    if (s.outlier) {
      ++outliers;
      EXPECT_NEAR(error, 0.5, 0.06);
    }
    if (error > 0.25) ++large_errors;
  }
  // Binomial counts within 4 sigma.
  EXPECT_NEAR(dropped, 0.05 * n, 4.0 * std::sqrt(0.05 * 0.95 * n));
  const double valid = n - dropped;
  EXPECT_NEAR(outliers, 0.01 * valid, 4.0 * std::sqrt(0.01 * 0.99 * valid));
  EXPECT_EQ(large_errors, outliers);  // every outlier stands out of 1 cm/s noise
}

TEST(DvlSimulator, TheSameSeedGivesTheSamePingsAndErrorsDoNotShiftEachOther) {
  DvlModel d;
  DvlModel with_outliers = d;
  with_outliers.outlier_fraction = 0.5;
  DvlSimulator a(TrajectoryModel(legs()), kLat, 0.0, d, 5);
  DvlSimulator b(TrajectoryModel(legs()), kLat, 0.0, d, 5);
  DvlSimulator c(TrajectoryModel(legs()), kLat, 0.0, with_outliers, 5);
  DvlSimulator other(TrajectoryModel(legs()), kLat, 0.0, d, 6);
  int differ = 0;
  for (int k = 0; k < 100; ++k) {
    const DvlSample sa = a.next();
    const DvlSample sb = b.next();
    const DvlSample sc = c.next();
    const DvlSample so = other.next();
    EXPECT_EQ(sa.velocity_d_m_s, sb.velocity_d_m_s);
    if (!sc.outlier) {
      EXPECT_EQ(sa.velocity_d_m_s, sc.velocity_d_m_s);
    }
    if (sa.velocity_d_m_s != so.velocity_d_m_s) ++differ;
  }
  EXPECT_EQ(differ, 100);
}

TEST(DvlSimulator, OutOfRangeSettingsNameTheKeyAndTheRange) {
  const TrajectoryModel model(legs());
  const auto message = [&](const DvlModel& d) {
    try {
      const DvlSimulator dvl(model, kLat, 0.0, d, 1);
    } catch (const SourceError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  DvlModel d;
  d.rate_hz = 0.0;
  EXPECT_EQ(message(d), "invalid DVL setting dvl.rate_hz = 0: expected (0, 100] Hz");
  d = DvlModel{};
  d.outlier_fraction = 1.5;
  EXPECT_EQ(message(d),
            "invalid DVL setting dvl.outlier_fraction = 1.5: expected [0, 1] (fraction)");
  d = DvlModel{};
  d.misalignment_deg = {0.0, 20.0, 0.0};
  EXPECT_EQ(message(d), "invalid DVL setting dvl.misalignment_deg[1] = 20: expected [-10, 10] deg");
  d = DvlModel{};
  d.dropouts = {{10.0, 0.0}};
  EXPECT_EQ(message(d),
            "invalid DVL setting dvl.dropouts[0].duration_s = 0: expected (0, 1e+07] s");
}

TEST(DvlSimulator, CsvHasTheDocumentedColumnsAndMarksDropouts) {
  test::TempDir dir;
  DvlModel d;
  d.dropouts = {{1.0, 0.5}};
  DvlSimulator dvl(TrajectoryModel(legs()), kLat, 0.0, d, 1);
  const std::string path = (dir / "dvl.csv").string();
  EXPECT_EQ(write_dvl_csv(path, dvl, 2.0), 11u);
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 12u);
  EXPECT_EQ(lines[0], "t_s,vx_m_s,vy_m_s,vz_m_s,sigma_m_s,valid");
  EXPECT_EQ(lines[1].substr(0, 9), "0.000000,");
  EXPECT_EQ(lines[1].substr(lines[1].size() - 11), ",0.010000,1");
  EXPECT_EQ(lines[6], "1.000000,nan,nan,nan,0.010000,0");  // ping 5 at 1.0 s
  EXPECT_EQ(lines[8], "1.400000,nan,nan,nan,0.010000,0");
  EXPECT_EQ(lines[9].back(), '1');
  EXPECT_THROW(write_dvl_csv("/nonexistent-dir/dvl.csv", dvl, 1.0), SourceError);
}

}  // namespace
}  // namespace gyrocompass::hal::sim
