#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string>

#include "gyrocompass/hal/option_values.hpp"
#include "gyrocompass/hal/sim/trajectory_model.hpp"

namespace gyrocompass::hal::sim {

/// A pressure depth sensor at lever_arm_b_m from the IMU (body axes). Depth is minus the
/// sensor's height above the WGS84 ellipsoid (the ellipsoid stands for the sea surface; tide,
/// waves and water density are not modelled): depth = -(h0 - down) + bias + noise.
struct DepthSensorModel {
  double rate_hz = 10.0;                                    ///< output rate [Hz], (0, 100]
  double noise_m = 0.01;                                    ///< white noise, 1 sigma [m], [0, 100]
  double bias_m = 0.0;                                      ///< constant bias [m], [-1000, 1000]
  Eigen::Vector3d lever_arm_b_m = Eigen::Vector3d::Zero();  ///< IMU -> sensor, body [m],
                                                            ///< [-1000, 1000]
};

inline constexpr NumberRange kDepthRateRange{0.0, 100.0, true, false, "Hz"};
inline constexpr NumberRange kDepthNoiseRange{0.0, 100.0, false, false, "m"};
inline constexpr NumberRange kDepthBiasRange{-1000.0, 1000.0, false, false, "m"};

/// Throws SourceError naming the first field out of range, e.g. "invalid depth sensor setting
/// depth_sensor.rate_hz = 0: expected (0, 100] Hz".
void validate(const DepthSensorModel& depth);

/// One depth reading.
struct DepthSample {
  double t_s = 0.0;           ///< [s] (the IMU time base)
  double depth_m = 0.0;       ///< measured depth [m], positive down
  double sigma_m = 0.0;       ///< the configured noise, 1 sigma [m]
  double true_depth_m = 0.0;  ///< error free
};

/// Readings of a depth sensor on a trajectory (origin at lat_deg / height_m), reading k at
/// t = k / rate_hz; one normal draw per reading from std::mt19937_64 seeded by
/// std::seed_seq{seed, 0xDE}.
class DepthSimulator {
 public:
  /// Throws SourceError naming the field and its allowed range.
  DepthSimulator(const TrajectoryModel& model, double height_m, DepthSensorModel depth,
                 std::uint64_t seed);

  [[nodiscard]] DepthSample next();
  [[nodiscard]] const DepthSensorModel& model() const noexcept { return depth_; }

 private:
  TrajectoryModel model_;
  double height_m_ = 0.0;
  DepthSensorModel depth_;
  std::uint64_t count_ = 0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

/// Writes the readings from t = 0 to duration_s inclusive as CSV, header
/// `t_s,depth_m,sigma_m`. Returns the lines written. Throws SourceError for an I/O error.
std::uint64_t write_depth_csv(const std::string& path, DepthSimulator& depth, double duration_s);

}  // namespace gyrocompass::hal::sim
