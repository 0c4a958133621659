#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "gyrocompass/hal/option_values.hpp"
#include "gyrocompass/hal/sim/trajectory_model.hpp"

namespace gyrocompass::hal::sim {

/// A scheduled loss of bottom lock: no valid velocity in [start_s, start_s + duration_s).
struct DvlDropout {
  double start_s = 0.0;     ///< [s], [0, 1e7]
  double duration_s = 0.0;  ///< [s], (0, 1e7]
};

/// A bottom-tracking Doppler velocity log. Its frame d is the body frame rotated by the mount
/// rotation R_bd = Rz(mount yaw) Ry(mount pitch) Rx(mount roll) (v_b = R_bd v_d); it sits at
/// lever_arm_b_m from the IMU (body axes). It measures, in its actual frame (the mount turned
/// by the small misalignment angles, R_bd_actual = R_bd Exp(misalignment)), its velocity over
/// the (earth-fixed) sea bed: v_d = (1 + scale_error) R_bd_actual^T (R_nb^T v_n + omega_eb_b x
/// lever_arm) + noise.
struct DvlModel {
  double rate_hz = 5.0;      ///< ping rate [Hz], (0, 100]
  double noise_m_s = 0.01;   ///< white noise per axis, 1 sigma [m/s], [0, 1]
  double scale_error = 0.0;  ///< velocity scale error [1] (0.002 = 0.2 %), [-0.1, 0.1]
  Eigen::Vector3d mount_rpy_deg = Eigen::Vector3d::Zero();     ///< roll, pitch, yaw of R_bd [deg],
                                                               ///< each [-180, 180]
  Eigen::Vector3d misalignment_deg = Eigen::Vector3d::Zero();  ///< unknown rotation about the
                                                               ///< DVL x, y, z [deg], [-10, 10]
  Eigen::Vector3d lever_arm_b_m = Eigen::Vector3d::Zero();     ///< IMU -> DVL, body [m], [-1000,
                                                               ///< 1000]
  std::vector<DvlDropout> dropouts;                            ///< scheduled losses of bottom lock
  double dropout_probability = 0.0;  ///< chance that a ping is invalid at random [1], [0, 1]
  double outlier_fraction = 0.0;     ///< chance that a valid ping is an outlier [1], [0, 1]
  double outlier_size_m_s = 0.5;     ///< an outlier's error: this magnitude in a random
                                     ///< direction [m/s], [0, 100]
};

inline constexpr NumberRange kDvlRateRange{0.0, 100.0, true, false, "Hz"};
inline constexpr NumberRange kDvlNoiseRange{0.0, 1.0, false, false, "m/s"};
inline constexpr NumberRange kDvlScaleErrorRange{-0.1, 0.1, false, false, "(fraction)"};
inline constexpr NumberRange kDvlMountRange{-180.0, 180.0, false, false, "deg"};
inline constexpr NumberRange kDvlMisalignmentRange{-10.0, 10.0, false, false, "deg"};
inline constexpr NumberRange kDropoutStartRange{0.0, 1e7, false, false, "s"};
inline constexpr NumberRange kDropoutDurationRange{0.0, 1e7, true, false, "s"};
inline constexpr NumberRange kProbabilityRange{0.0, 1.0, false, false, "(fraction)"};
inline constexpr NumberRange kOutlierSizeRange{0.0, 100.0, false, false, "m/s"};

/// Throws SourceError naming the first field out of range, e.g. "invalid DVL setting
/// dvl.rate_hz = 0: expected (0, 100] Hz".
void validate(const DvlModel& dvl);

/// One ping.
struct DvlSample {
  double t_s = 0.0;  ///< time of the ping [s] (the IMU time base)
  Eigen::Vector3d velocity_d_m_s = Eigen::Vector3d::Zero();  ///< measured, DVL frame [m/s];
                                                             ///< NaN when not valid
  double sigma_m_s = 0.0;  ///< figure of merit: the configured 1-sigma noise per axis [m/s]
  bool valid = false;      ///< false during a dropout (bottom lock lost)
  bool outlier = false;    ///< truth: an outlier (the DVL still reports it valid)
  Eigen::Vector3d true_velocity_d_m_s = Eigen::Vector3d::Zero();  ///< error-free, DVL frame
};

/// Pings of a DVL on a trajectory (origin at lat_deg / height_m), ping k at t = k / rate_hz.
/// Draws per ping, always in this order whatever the settings (so changing one error leaves
/// the others' draws alone): dropout uniform, outlier uniform, noise x, y, z, outlier
/// direction x, y, z (normals). The generator is std::mt19937_64 seeded by
/// std::seed_seq{seed, 0xD7} (a stream separate from the IMU noise of the same seed).
class DvlSimulator {
 public:
  /// Throws SourceError naming the field and its allowed range.
  DvlSimulator(const TrajectoryModel& model, double lat_deg, double height_m, DvlModel dvl,
               std::uint64_t seed);

  /// The next ping (k = 0, 1, ...).
  [[nodiscard]] DvlSample next();
  /// The error-free DVL-frame velocity at t_s [m/s].
  [[nodiscard]] Eigen::Vector3d true_velocity_d_m_s(double t_s) const;

  [[nodiscard]] const DvlModel& model() const noexcept { return dvl_; }

 private:
  TrajectoryModel model_;
  double lat_deg_ = 0.0;
  double height_m_ = 0.0;
  DvlModel dvl_;
  Eigen::Matrix3d R_db_actual_ = Eigen::Matrix3d::Identity();  // body -> actual DVL frame
  std::uint64_t count_ = 0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

/// Writes the pings from t = 0 to duration_s inclusive as CSV, header
/// `t_s,vx_m_s,vy_m_s,vz_m_s,sigma_m_s,valid` (velocity in the DVL frame; `nan` and valid 0
/// during a dropout). Returns the lines written. Throws SourceError for an I/O error naming
/// the path.
std::uint64_t write_dvl_csv(const std::string& path, DvlSimulator& dvl, double duration_s);

}  // namespace gyrocompass::hal::sim
