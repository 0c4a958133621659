#include "gyrocompass/hal/sim/dvl_simulator.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <utility>

#include "gyrocompass/common/units.hpp"
#include "gyrocompass/hal/sim/local_earth.hpp"
#include "setting_check.hpp"

namespace gyrocompass::hal::sim {
namespace {

using common::kRadPerDeg;
constexpr std::uint64_t kDvlStream = 0xD7;

void check(const std::string& field, double value, const NumberRange& range) {
  check_setting("DVL", "dvl." + field, value, range);
}

Eigen::Matrix3d zyx(const Eigen::Vector3d& rpy_deg) {
  return (Eigen::AngleAxisd(rpy_deg.z() * kRadPerDeg, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy_deg.y() * kRadPerDeg, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy_deg.x() * kRadPerDeg, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Matrix3d rotation_vector(const Eigen::Vector3d& angles_rad) {
  const double angle = angles_rad.norm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, angles_rad / angle).toRotationMatrix();
}

}  // namespace

void validate(const DvlModel& dvl) {
  check("rate_hz", dvl.rate_hz, kDvlRateRange);
  check("noise_m_s", dvl.noise_m_s, kDvlNoiseRange);
  check("scale_error", dvl.scale_error, kDvlScaleErrorRange);
  for (int i = 0; i < 3; ++i) {
    const std::string index = "[" + std::to_string(i) + "]";
    check("mount_rpy_deg" + index, dvl.mount_rpy_deg[i], kDvlMountRange);
    check("misalignment_deg" + index, dvl.misalignment_deg[i], kDvlMisalignmentRange);
    check("lever_arm_m" + index, dvl.lever_arm_b_m[i], kLeverArmRange);
  }
  for (std::size_t i = 0; i < dvl.dropouts.size(); ++i) {
    const std::string at = "dropouts[" + std::to_string(i) + "].";
    check(at + "start_s", dvl.dropouts[i].start_s, kDropoutStartRange);
    check(at + "duration_s", dvl.dropouts[i].duration_s, kDropoutDurationRange);
  }
  check("dropout_probability", dvl.dropout_probability, kProbabilityRange);
  check("outlier_fraction", dvl.outlier_fraction, kProbabilityRange);
  check("outlier_size_m_s", dvl.outlier_size_m_s, kOutlierSizeRange);
}

DvlSimulator::DvlSimulator(const TrajectoryModel& model, double lat_deg, double height_m,
                           DvlModel dvl, std::uint64_t seed)
    : model_(model), lat_deg_(lat_deg), height_m_(height_m), dvl_(std::move(dvl)) {
  validate(dvl_);
  const Eigen::Matrix3d R_bd_actual =
      zyx(dvl_.mount_rpy_deg) * rotation_vector(dvl_.misalignment_deg * kRadPerDeg);
  R_db_actual_ = R_bd_actual.transpose();
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(kDvlStream)};
  rng_.seed(sequence);
}

Eigen::Vector3d DvlSimulator::true_velocity_d_m_s(double t_s) const {
  const TrajectoryModel::State s = model_.at(t_s);
  // Rate of the body w.r.t. the earth: with travel the local-level frame turns at the
  // transport rate (as in IncrementGenerator); without, it is fixed.
  Eigen::Vector3d omega_eb_b = s.omega_nb_b_rad_s;
  if (model_.trajectory().travels()) {
    const LocalEarth earth = local_earth_at(lat_deg_, height_m_, s.position_n_m);
    omega_eb_b += s.R_nb.transpose() * earth.transport_rate_n_rad_s(s.velocity_n_m_s);
  }
  const Eigen::Vector3d v_b =
      s.R_nb.transpose() * s.velocity_n_m_s + omega_eb_b.cross(dvl_.lever_arm_b_m);
  return R_db_actual_ * v_b;
}

DvlSample DvlSimulator::next() {
  DvlSample sample;
  sample.t_s = static_cast<double>(count_++) / dvl_.rate_hz;
  sample.sigma_m_s = dvl_.noise_m_s;
  sample.true_velocity_d_m_s = true_velocity_d_m_s(sample.t_s);
  const double dropout_draw = uniform_(rng_);
  const double outlier_draw = uniform_(rng_);
  Eigen::Vector3d noise;
  Eigen::Vector3d direction;
  for (int i = 0; i < 3; ++i) noise[i] = normal_(rng_);
  for (int i = 0; i < 3; ++i) direction[i] = normal_(rng_);

  bool dropped = dropout_draw < dvl_.dropout_probability;
  for (const DvlDropout& d : dvl_.dropouts) {
    if (sample.t_s >= d.start_s && sample.t_s < d.start_s + d.duration_s) dropped = true;
  }
  if (dropped) {
    sample.velocity_d_m_s.setConstant(std::numeric_limits<double>::quiet_NaN());
    return sample;
  }
  sample.valid = true;
  sample.velocity_d_m_s =
      (1.0 + dvl_.scale_error) * sample.true_velocity_d_m_s + dvl_.noise_m_s * noise;
  if (outlier_draw < dvl_.outlier_fraction && direction.norm() > 0.0) {
    sample.outlier = true;
    sample.velocity_d_m_s += dvl_.outlier_size_m_s * direction.normalized();
  }
  return sample;
}

std::uint64_t write_dvl_csv(const std::string& path, DvlSimulator& dvl, double duration_s) {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "w"),
                                                             &std::fclose);
  if (!file) throw SourceError("cannot write the DVL file '" + path + "'");
  std::fputs("t_s,vx_m_s,vy_m_s,vz_m_s,sigma_m_s,valid\n", file.get());
  const auto lines =
      static_cast<std::uint64_t>(std::floor(duration_s * dvl.model().rate_hz + 1e-9)) + 1;
  for (std::uint64_t i = 0; i < lines; ++i) {
    const DvlSample s = dvl.next();
    if (s.valid) {
      std::fprintf(file.get(), "%.6f,%.6f,%.6f,%.6f,%.6f,1\n", s.t_s, s.velocity_d_m_s.x(),
                   s.velocity_d_m_s.y(), s.velocity_d_m_s.z(), s.sigma_m_s);
    } else {
      std::fprintf(file.get(), "%.6f,nan,nan,nan,%.6f,0\n", s.t_s, s.sigma_m_s);
    }
  }
  if (std::ferror(file.get()) != 0) throw SourceError("error writing the DVL file '" + path + "'");
  return lines;
}

}  // namespace gyrocompass::hal::sim
