#pragma once
// Test-side simulation of a static (or slowly turned) IMU: truth from Eigen AngleAxis rotations,
// white noise from std::mt19937_64 + std::normal_distribution. Independent of the hal layer.

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "gyrocompass/estimator/alignment/static_aligner.hpp"
#include "gyrocompass/estimator/earth_model.hpp"
#include "gyrocompass/estimator/noise_model.hpp"

namespace gyrocompass::estimator::testing {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDeg = kPi / 180.0;
/// Standard gravity g0 [m/s^2]: the definition of the unit "g" (used to fake a sensor that
/// reports in g); local gravity always comes from EarthModel.
inline constexpr double kStandardGravity = 9.80665;

/// Body -> NED from ZYX Euler angles, built from Eigen rotations (independent of
/// rotation_from_euler).
inline Eigen::Matrix3d truth_rotation(double roll_rad, double pitch_rad, double heading_rad) {
  return (Eigen::AngleAxisd(heading_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// Signed smallest difference a - b of two angles, in (-pi, pi].
inline double angle_diff(double a_rad, double b_rad) {
  return std::remainder(a_rad - b_rad, 2.0 * kPi);
}

/// What a perfect static IMU with attitude R_nb measures.
struct BodyTruth {
  Eigen::Vector3d gyro_rad_s;
  Eigen::Vector3d accel_m_s2;
};
inline BodyTruth static_truth(const EarthModel& earth, const Eigen::Matrix3d& R_nb) {
  return {R_nb.transpose() * earth.omega_ie_n_rad_s(),
          R_nb.transpose() * (-earth.gravity_n_m_s2())};
}

/// Generates samples at a fixed rate with white noise of the given densities.
class StaticImuSim {
 public:
  StaticImuSim(const EarthModel& earth, const NoiseModel& noise, double rate_hz, std::uint64_t seed)
      : earth_(earth),
        rng_(seed),
        rate_hz_(rate_hz),
        gyro_sigma_(noise.gyro_arw_rad_sqrt_s * std::sqrt(rate_hz)),
        accel_sigma_(noise.accel_vrw_m_s_sqrt_s * std::sqrt(rate_hz)) {}

  void set_attitude(const Eigen::Matrix3d& R_nb) { R_nb_ = R_nb; }
  const Eigen::Matrix3d& attitude() const { return R_nb_; }
  /// Extra angular rate about the NED down axis (turning in heading) [rad/s].
  void set_heading_rate(double rate_rad_s) { heading_rate_ = rate_rad_s; }
  std::uint64_t index() const { return index_; }
  double rate_hz() const { return rate_hz_; }
  double time_s() const { return static_cast<double>(index_) / rate_hz_; }
  /// Skips `seconds` of samples (a gap in the stream).
  void skip(double seconds) {
    index_ += static_cast<std::uint64_t>(std::llround(seconds * rate_hz_));
  }

  /// The next sample; advances the attitude by the heading rate over one period.
  ImuMeasurement next() {
    ImuMeasurement m;
    m.t_ns = std::llround(static_cast<double>(index_) * 1.0e9 / rate_hz_) + t0_ns_;
    const Eigen::Vector3d omega_n =
        earth_.omega_ie_n_rad_s() + Eigen::Vector3d(0.0, 0.0, heading_rate_);
    m.gyro_rad_s = R_nb_.transpose() * omega_n;
    m.accel_m_s2 = R_nb_.transpose() * (-earth_.gravity_n_m_s2());
    for (int i = 0; i < 3; ++i) {
      m.gyro_rad_s[i] += gyro_sigma_ * n01_(rng_);
      m.accel_m_s2[i] += accel_sigma_ * n01_(rng_);
    }
    if (heading_rate_ != 0.0) {
      R_nb_ =
          Eigen::AngleAxisd(heading_rate_ / rate_hz_, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
          R_nb_;
    }
    ++index_;
    return m;
  }
  void set_t0_ns(std::int64_t t0_ns) { t0_ns_ = t0_ns; }

 private:
  EarthModel earth_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> n01_{0.0, 1.0};
  double rate_hz_;
  double gyro_sigma_;
  double accel_sigma_;
  Eigen::Matrix3d R_nb_ = Eigen::Matrix3d::Identity();
  double heading_rate_ = 0.0;
  std::uint64_t index_ = 0;
  std::int64_t t0_ns_ = 0;
};

/// Feeds round(seconds * rate) samples; returns the number fed.
inline std::uint64_t feed(StaticAligner& aligner, StaticImuSim& sim, double seconds) {
  const auto n = static_cast<std::uint64_t>(std::llround(seconds * sim.rate_hz()));
  for (std::uint64_t i = 0; i < n; ++i) {
    aligner.add(sim.next());
  }
  return n;
}

}  // namespace gyrocompass::estimator::testing
