#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "gyrocompass/common/units.hpp"
#include "gyrocompass/hal/option_values.hpp"
#include "gyrocompass/hal/playback_speed.hpp"
#include "gyrocompass/hal/rotation_format.hpp"
#include "gyrocompass/hal/sim/increment_generator.hpp"
#include "gyrocompass/hal/sim/sim_pose.hpp"
#include "gyrocompass/hal/sim/trajectory.hpp"

namespace gyrocompass::hal::sim {

/// Allowed ranges, shared by validate() and the sim:// option parser.
inline constexpr NumberRange kHeadingRange{-360.0, 360.0, false, false, "deg"};
inline constexpr NumberRange kPitchRange{-90.0, 90.0, false, false, "deg"};
inline constexpr NumberRange kRollRange{-180.0, 180.0, false, false, "deg"};
inline constexpr NumberRange kLatitudeRange{-90.0, 90.0, false, false, "deg"};
inline constexpr NumberRange kHeightRange{-12000.0, 50000.0, false, false, "m"};
inline constexpr NumberRange kArwRange{0.0, 10.0, false, false, "deg/sqrt(h)"};
inline constexpr NumberRange kAccelNoiseRange{0.0, 100.0, false, false, "mg/sqrt(Hz)"};
inline constexpr NumberRange kGyroBiasRange{-36000.0, 36000.0, false, false, "deg/h"};
inline constexpr NumberRange kAccelBiasRange{-1000.0, 1000.0, false, false, "mg"};
/// Coloured noise levels (rate random walk deg/h/sqrt(h), bias instabilities deg/h or mg).
inline constexpr NumberRange kColouredNoiseRange{0.0, 100.0, false, false, ""};
inline constexpr NumberRange kCorrelationTimeRange{1.0, 1e6, false, false, "s"};
/// kColouredNoiseRange with the unit of each level, for messages.
inline constexpr NumberRange kGyroRrwRange{kColouredNoiseRange.min, kColouredNoiseRange.max, false,
                                           false, "deg/h/sqrt(h)"};
inline constexpr NumberRange kGyroBiasInstabilityRange{
    kColouredNoiseRange.min, kColouredNoiseRange.max, false, false, "deg/h"};
inline constexpr NumberRange kAccelBiasInstabilityRange{
    kColouredNoiseRange.min, kColouredNoiseRange.max, false, false, "mg"};
inline constexpr NumberRange kDurationRange{0.0, 1e7, false, false, "s (0 = unlimited)"};
inline constexpr NumberRange kRateRange{0.0, common::kMaxImuRate_hz, true, false, "Hz"};
inline constexpr NumberRange kTemperatureRange{-40.0, 85.0, false, false, "degC"};
inline constexpr NumberRange kHoldRange{0.0, 1e6, true, false, "s"};
inline constexpr NumberRange kTransitionRange{0.0, 3600.0, false, false, "s"};

/// A static KVH 1750 on the WGS84 earth: error-free earth rate and normal gravity in the body
/// frame plus white noise and constant biases, emitted as Format A frames.
/// Attitude: ZYX Euler angles (heading about down, then pitch about the new y, then roll about
/// the new x) of the body (= IMU case axes) with respect to NED, R_nb = Rz(heading) Ry(pitch)
/// Rx(roll) maps body vectors to NED.
///
/// Multi-pose recordings (calibration campaigns): when `poses` is not empty the IMU holds each
/// pose in turn, rotating between them (see PoseSchedule); heading_deg, pitch_deg, roll_deg and
/// duration_s are then ignored and the recording lasts schedule_duration_s().
struct SimConfig {
  double heading_deg = 0.0;              ///< heading (yaw) [deg], [-360, 360], clockwise from north
  double pitch_deg = 0.0;                ///< pitch [deg], [-90, 90], nose up positive
  double roll_deg = 0.0;                 ///< roll [deg], [-180, 180], right side down positive
  double lat_deg = 49.0;                 ///< geodetic latitude [deg], [-90, 90]
  double height_m = 0.0;                 ///< height above the WGS84 ellipsoid [m], [-12000, 50000]
  double arw_deg_sqrt_h = 0.012;         ///< gyro angle random walk [deg/sqrt(h)], [0, 10]
  double accel_noise_mg_sqrt_hz = 0.12;  ///< accel white-noise density [mg/sqrt(Hz)], [0, 100]
  std::array<double, 3> gyro_bias_deg_h{};  ///< constant gyro bias, body X/Y/Z [deg/h], each
                                            ///< in [-36000, 36000]
  std::array<double, 3> accel_bias_mg{};    ///< constant accel bias, body X/Y/Z [mg], each in
                                            ///< [-1000, 1000] (1 mg = 1e-3 standard gravity)
  std::uint64_t seed = 1;                   ///< std::mt19937_64 seed; same seed, same stream
  double duration_s = 60.0;  ///< emits round(duration_s * rate_hz) frames, then ends;
                             ///< 0 = unlimited; [0, 1e7] s
  double rate_hz = 1000.0;   ///< output data rate [Hz], (0, 10000]
  RotationFormat rotation = RotationFormat::kDelta;  ///< gyro fields: delta angle or rate
  PlaybackSpeed speed = PlaybackSpeed::realtime();   ///< live device by default; tests use max
  double temperature_c = 40.0;  ///< reported temperature [degC], [-40, 85], rounded to 1 degC
  /// Pose schedule of a multi-pose recording; empty = the single static pose above.
  std::vector<SimPose> poses;
  /// Moving base (sway, maneuvers, translation, lever arm). Its base attitude is
  /// heading_deg/pitch_deg/roll_deg above (the trajectory's own base fields are ignored); not
  /// allowed together with poses. When it moves, or a quantum is set, the frames come from an
  /// IncrementGenerator (exact increments) instead of the static means.
  Trajectory trajectory;
  double gyro_quantum_rad = 0.0;   ///< delta-angle count [rad], [0, 0.01]; 0 = not quantised
  double accel_quantum_m_s = 0.0;  ///< delta-velocity count [m/s], [0, 1]; 0 = not quantised
  /// Coloured noise as in ImuErrorModel (0 = none), per axis, independent; any level > 0 makes
  /// the frames come from an IncrementGenerator. Not allowed together with poses.
  double gyro_rrw_deg_h_sqrt_h = 0.0;        ///< gyro rate random walk [deg/h/sqrt(h)], [0, 100]
  double gyro_bias_instability_deg_h = 0.0;  ///< Gauss-Markov gyro bias sigma [deg/h], [0, 100]
  double accel_bias_instability_mg = 0.0;    ///< Gauss-Markov accel bias sigma [mg], [0, 100]
  double bias_correlation_time_s = 300.0;    ///< of both Gauss-Markov biases [s], [1, 1e6]
};

/// config.trajectory with its base attitude taken from config.heading_deg/pitch_deg/roll_deg.
[[nodiscard]] Trajectory effective_trajectory(const SimConfig& config);

/// True when the frames come from an IncrementGenerator: a moving trajectory, a quantum > 0 or
/// a coloured noise level > 0.
[[nodiscard]] bool uses_increments(const SimConfig& config) noexcept;

/// True when a coloured noise level (rate random walk, a bias instability) is > 0.
[[nodiscard]] bool has_coloured_noise(const SimConfig& config) noexcept;

/// The sensor errors of `config` for an IncrementGenerator (noise, biases, quanta, coloured
/// noise, seed).
[[nodiscard]] ImuErrorModel imu_error_model(const SimConfig& config);

/// Length of the recording [s]: duration_s for a single pose (0 = unlimited), else the sum of
/// the holds and of the transitions after the first pose.
[[nodiscard]] double schedule_duration_s(const SimConfig& config) noexcept;

/// Throws SourceError naming the first field out of range (or a duration shorter than one
/// frame).
void validate(const SimConfig& config);

/// Frames the simulation emits: round(schedule_duration_s * rate_hz); 0 = unlimited.
[[nodiscard]] std::uint64_t frame_limit(const SimConfig& config) noexcept;

}  // namespace gyrocompass::hal::sim
