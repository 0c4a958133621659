#pragma once

#include <Eigen/Core>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "gyrocompass/component/publisher.hpp"
#include "gyrocompass/config/config.hpp"
#include "gyrocompass/estimator/alignment/aligner.hpp"
#include "gyrocompass/hal/imu_source.hpp"
#include "gyrocompass/runtime/console_status.hpp"
#include "gyrocompass/runtime/device_time_pacer.hpp"
#include "gyrocompass/runtime/rate_meter.hpp"
#include "gyrocompass/runtime/stamp_clock.hpp"

namespace gyrocompass::nmea {
class Output;
}  // namespace gyrocompass::nmea

namespace gyrocompass::component {

class Ros2Mirror;
class InputController;
struct CalibrationRecord;

/// How a run ended and what it produced.
struct RunSummary {
  estimator::AlignmentSolution solution;  ///< the final solution (also published)
  hal::SourceHealth source_health;        ///< decoder counters at the end
  std::string source_description;         ///< ImuSource::describe()
  std::uint64_t samples_total = 0;        ///< samples read from the source
  std::uint64_t published_count = 0;      ///< DDS writes that succeeded
  std::uint64_t publish_errors = 0;       ///< DDS writes that failed
  bool end_of_stream = false;             ///< the source ended (else stop() was called)
  bool readers_acked = true;              ///< matched readers acknowledged the final samples
};

/// "ALIGNED heading 123.41 +/- 0.76 deg ... ; 30000 samples, 302 published, 0 publish errors".
[[nodiscard]] std::string summary_text(const RunSummary& summary);

/// The gyrocompass DDS component: reads the IMU source, feeds the static aligner, publishes
/// Heading and Attitude at heading_rate_hz and Health at health_rate_hz, both paced by device
/// time (so file playback is deterministic at any speed); Health also goes out on the wall clock
/// while the source stalls. The sample loop never throws and never blocks on DDS.
class Component {
 public:
  /// Read timeout of the sample loop: the longest a stop() waits to be noticed.
  static constexpr std::chrono::milliseconds kReadTimeout{100};
  /// How long the end of a run waits for readers to acknowledge the final samples.
  static constexpr std::chrono::seconds kFinalAckTimeout{2};

  /// @param config validated configuration (sensor_id, latitude/height, alignment, rates, domain)
  /// @param source an opened IMU source (hal::open_source)
  /// @param console where status goes; nullptr: decide by isatty(stderr)
  /// @throws std::invalid_argument for an out-of-range earth/aligner setting, dds::Error when a
  ///         DDS entity cannot be created.
  Component(const config::Config& config, std::unique_ptr<hal::ImuSource> source,
            std::unique_ptr<runtime::ConsoleStatus> console = nullptr);
  ~Component();
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  /// Runs until the source ends or stop() is called, then publishes the final state, waits
  /// (at most kFinalAckTimeout) for readers to acknowledge it and returns.
  RunSummary run();
  /// The calibration in use (e.g. from --calibration FILE): its biases replace the
  /// configuration's; it is what the Calibration topic carries (else the config biases, method
  /// "config"). Call before run().
  void use_calibration(const CalibrationRecord& record);

  /// Asks run() to return; async-signal-safe (an atomic store), callable from any thread.
  void stop() noexcept { stop_requested_.store(true, std::memory_order_relaxed); }

 private:
  void on_sample(const hal::ImuSample& sample);
  /// Heading and Attitude of the current solution; source_fault marks them FAULT (no data).
  void publish_solution(bool source_fault = false);
  void publish_health(gyrocompass_SourceState source_state);
  /// Navigation (and the ROS 2 Odometry) of the filter, when it runs.
  void publish_navigation();
  void note_source_error();
  /// Logs what changed in the writers' listener counts since the last call (from the loop).
  void log_dds_status(const PublisherStatus& status);

  config::Config config_;
  std::unique_ptr<hal::ImuSource> source_;
  std::string source_description_;
  double nominal_rate_hz_;
  // One sample's interval at the nominal rate [ns] (0 when the rate is not known): a sample
  // at t covers [t, t + interval), so the pacers of Heading/Attitude are asked at its end.
  std::int64_t sample_interval_ns_;
  estimator::Aligner aligner_;  // alignment.method: triad or filter
  // Earth rate in NED at config_.latitude_deg (which a Position input may change), for the
  // NMEA rate of turn; recomputed when the latitude changes.
  double earth_rate_latitude_deg_ = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3d omega_ie_n_rad_s_ = Eigen::Vector3d::Zero();
  Publisher publisher_;
  std::unique_ptr<runtime::ConsoleStatus> console_;
  runtime::StampClock stamp_clock_;
  runtime::DeviceTimePacer heading_pacer_;
  runtime::DeviceTimePacer attitude_pacer_;  // publish.attitude_rate_hz
  bool attitude_due_ = false;                // the attitude grid passed since the last Attitude
  bool final_publish_ = false;  // the end of run(): Attitude goes out with the last Heading
  estimator::AlignmentState last_attitude_state_ = estimator::AlignmentState::kWaiting;
  runtime::DeviceTimePacer health_pacer_;
  runtime::RateMeter rate_meter_;
  std::atomic<bool> stop_requested_{false};
  std::uint64_t samples_total_ = 0;
  double temperature_c_ = 0.0;
  std::int64_t last_t_ns_ = 0;
  std::uint64_t publish_errors_seen_ = 0;
  std::string last_error_;  // most recent source or publish error
  std::optional<runtime::DeviceTimePacer>
      imu_pacer_;  // ImuSample decimation (publish.imu_rate_hz > 0)
  // Navigation on its device-time grid (publish.navigation_rate_hz > 0)
  std::optional<runtime::DeviceTimePacer> navigation_pacer_;
  WriterStatusCounts dds_status_seen_;  // listener counts at the last log_dds_status()
  std::unique_ptr<nmea::Output> nmea_;  // NMEA 0183 output (nmea.enabled), else nullptr
  std::unique_ptr<Ros2Mirror> ros2_;    // ROS 2 mirror (ros2.enabled), else nullptr
  // Command/Position readers, Calibration writer, calibration campaign (acts on config_ and
  // aligner_).
  std::unique_ptr<InputController> inputs_;
};

}  // namespace gyrocompass::component
