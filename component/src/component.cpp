#include "gyrocompass/component/component.hpp"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cmath>
#include <thread>
#include <utility>

#include "gyrocompass/component/attitude_message.hpp"
#include "gyrocompass/component/heading_message.hpp"
#include "gyrocompass/component/health_message.hpp"
#include "gyrocompass/component/idl_time.hpp"
#include "gyrocompass/component/imu_measurement.hpp"
#include "gyrocompass/component/input_controller.hpp"
#include "gyrocompass/component/navigation_message.hpp"
#include "gyrocompass/component/ros2_mirror.hpp"
#include "gyrocompass/runtime/imu_measurement.hpp"
#include "gyrocompass/runtime/nmea_output.hpp"

namespace gyrocompass::component {

namespace {

std::int64_t steady_ns() noexcept {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

PublisherSettings publisher_settings(const config::Config& c) {
  return {.domain_id = c.domain_id,
          .navigation = {.publish_rate_hz = c.heading_rate_hz,
                         .attitude_rate_hz = c.attitude_rate_hz,
                         .ownership = c.ownership,
                         .ownership_strength = c.ownership_strength},
          .imu_samples = c.imu_rate_hz > 0.0,
          .navigation_rate_hz = c.navigation_rate_hz};
}

}  // namespace

std::string summary_text(const RunSummary& s) {
  std::string text = fmt::format("final: {}; {} samples, {} published, {} publish errors",
                                 runtime::status_text(s.solution), s.samples_total,
                                 s.published_count, s.publish_errors);
  text += s.end_of_stream ? ", end of stream" : ", stopped";
  if (!s.readers_acked) text += ", not all readers acknowledged the final samples";
  return text;
}

Component::Component(const config::Config& config, std::unique_ptr<hal::ImuSource> source,
                     std::unique_ptr<runtime::ConsoleStatus> console)
    : config_(config),
      source_(std::move(source)),
      source_description_(source_->describe()),
      nominal_rate_hz_(source_->nominal_rate_hz()),
      sample_interval_ns_(nominal_rate_hz_ > 0.0 ? std::llround(1e9 / nominal_rate_hz_) : 0),
      aligner_(config::make_aligner(config_,
                                    estimator::EarthModel(config_.latitude_deg, config_.height_m))),
      publisher_(publisher_settings(config_)),
      console_(console ? std::move(console)
                       : std::make_unique<runtime::ConsoleStatus>(::isatty(STDERR_FILENO) == 1)),
      heading_pacer_(config_.heading_rate_hz),
      attitude_pacer_(config_.attitude_rate_hz > 0.0 ? config_.attitude_rate_hz
                                                     : config_.heading_rate_hz),
      health_pacer_(config_.health_rate_hz) {
  spdlog::info(
      "source {}; sensor_id {}; latitude {} deg, height {} m; method {}, window {} s; DDS domain "
      "{}",
      source_description_, config_.sensor_id, config_.latitude_deg, config_.height_m,
      estimator::to_string(aligner_.method()), config_.alignment.window_s, config_.domain_id);
  // THS says S (simulator) instead of A for a heading that comes from the simulated IMU.
  nmea_ = runtime::make_nmea_output(config_.nmea, config_.source.rfind("sim:", 0) == 0);
  if (config_.ros2.enabled) {
    // White rate noise averaged over one Heading period: variance arw^2 / T (Odometry twist).
    const double arw = config_.alignment.noise.gyro_arw_rad_sqrt_s;
    ros2_ = std::make_unique<Ros2Mirror>(
        publisher_.participant(), config_.ros2.ros_namespace, config_.alignment.gyro_bias_rad_s,
        config_.alignment.accel_bias_m_s2, arw * arw * config_.heading_rate_hz);
  }
  if (config_.imu_rate_hz > 0.0) imu_pacer_.emplace(config_.imu_rate_hz);
  if (config_.navigation_rate_hz > 0.0) navigation_pacer_.emplace(config_.navigation_rate_hz);
  inputs_ = std::make_unique<InputController>(publisher_.participant(),
                                              AlignmentControl(config_, aligner_), stamp_clock_);
  spdlog::info("DDS profile {}; Heading/Attitude ownership {} (strength {}); ImuSample {}",
               config::to_string(config_.dds_profile), config::to_string(config_.ownership),
               config_.ownership_strength,
               imu_pacer_
                   ? fmt::format("{} Hz in partition {}", config_.imu_rate_hz, kOnboardPartition)
                   : std::string("off"));
}

Component::~Component() = default;

void Component::use_calibration(const CalibrationRecord& record) {
  inputs_->use_calibration(record);
}

void Component::publish_solution(bool source_fault) {
  estimator::AlignmentSolution solution = aligner_.solution();
  // No IMU data: the last estimate goes out marked FAULT so that readers stop trusting it.
  if (source_fault) solution.state = estimator::AlignmentState::kFault;
  const gyrocompass_Time stamp = to_idl_time(stamp_clock_.host_ns(solution.t_ns));
  const gyrocompass_Heading heading = make_heading(
      solution, config_.sensor_id, stamp, config_.alignment.window_s, config_.latitude_deg);
  const gyrocompass_Attitude attitude = make_attitude(solution, config_.sensor_id, stamp);
  publisher_.publish(heading);
  // Attitude on its own grid (publish.attitude_rate_hz, a divisor of the Heading rate on a
  // tether), and always on a state change, a fault and at the end.
  if (attitude_due_ || source_fault || solution.state != last_attitude_state_ || final_publish_) {
    publisher_.publish(attitude);
    last_attitude_state_ = solution.state;
  }
  attitude_due_ = false;
  if (ros2_) ros2_->publish(heading, attitude);
  console_->update(solution, last_t_ns_);
}

void Component::publish_navigation() {
  const estimator::NavigationSolution* navigation = aligner_.navigation();
  if (navigation == nullptr || !navigation->valid) return;  // triad, or the filter not running
  const gyrocompass_Navigation msg =
      make_navigation(*navigation, aligner_.solution().state, config_.sensor_id,
                      to_idl_time(stamp_clock_.host_ns(navigation->t_ns)));
  publisher_.publish(msg);
  if (ros2_) ros2_->publish(msg);
}

void Component::publish_health(gyrocompass_SourceState source_state) {
  const hal::SourceHealth health = source_->health();
  const std::string bit_summary = health.bit.summary();
  const PublisherStatus dds_status = publisher_.status();
  log_dds_status(dds_status);
  if (publisher_.publish_errors() != publish_errors_seen_) {
    publish_errors_seen_ = publisher_.publish_errors();
    last_error_ = publisher_.last_error();
  }
  const HealthInputs inputs{.sensor_id = config_.sensor_id,
                            .stamp = to_idl_time(runtime::wall_clock_ns()),
                            .source_description = source_description_,
                            .source = health,
                            .solution = aligner_.solution(),
                            .source_state = source_state,
                            .samples_total = samples_total_,
                            .measured_rate_hz = rate_meter_.update(samples_total_, steady_ns()),
                            .nominal_rate_hz = nominal_rate_hz_,
                            .temperature_c = temperature_c_,
                            // this report itself is counted once it is written
                            .published_count = publisher_.published_count(),
                            .publish_errors = publisher_.publish_errors(),
                            .last_error = last_error_,
                            .bit_summary = bit_summary,
                            .dds_status = dds_status,
                            .inputs = inputs_->health()};
  publisher_.publish(make_health(inputs));
}

void Component::log_dds_status(const PublisherStatus& status) {
  const WriterStatusCounts now = status.total();
  const WriterStatusCounts& seen = dds_status_seen_;
  if (now.reader_matches != seen.reader_matches || now.matched_readers != seen.matched_readers) {
    spdlog::info("DDS readers matched: Heading {}, Attitude {}, Health {} ({} matches since start)",
                 status.heading.matched_readers, status.attitude.matched_readers,
                 status.health.matched_readers, now.reader_matches);
  }
  if (now.incompatible_qos != seen.incompatible_qos) {
    spdlog::warn(
        "DDS: {} reader(s) refused for incompatible QoS (last policy: {}); see docs/qos.md",
        now.incompatible_qos - seen.incompatible_qos,
        dds_qos_policy_name(now.last_incompatible_policy));
  }
  if (now.deadlines_missed != seen.deadlines_missed) {
    spdlog::warn("DDS: {} offered deadline(s) missed on Heading/Attitude",
                 now.deadlines_missed - seen.deadlines_missed);
  }
  if (now.liveliness_lost != seen.liveliness_lost) {
    spdlog::warn("DDS: writer liveliness lost {} time(s)",
                 now.liveliness_lost - seen.liveliness_lost);
  }
  dds_status_seen_ = now;
}

void Component::note_source_error() {
  std::string text = source_->health().last_error;
  if (text.empty()) text = "read error";
  if (text != last_error_) spdlog::warn("source {}: {}", source_description_, text);
  last_error_ = std::move(text);
}

void Component::on_sample(const hal::ImuSample& sample) {
  if (!stamp_clock_.anchored()) stamp_clock_.anchor(sample.t_ns, runtime::wall_clock_ns());
  ++samples_total_;
  last_t_ns_ = sample.t_ns;
  temperature_c_ = sample.temperature_c;
  const estimator::AlignmentState before = aligner_.solution().state;
  const estimator::ImuMeasurement measurement = runtime::to_measurement(sample);
  if (ros2_) ros2_->add(measurement);
  // During a calibration campaign the samples go to it, not to the aligner.
  const bool to_campaign = inputs_->on_measurement(measurement);
  const estimator::AlignmentState after =
      to_campaign ? aligner_.solution().state : aligner_.add(measurement);
  if (!to_campaign) inputs_->after_alignment();  // north-finding guide, once per block
  // The pacers run on every sample so that their grids never depend on state changes. They are
  // asked at the end of the sample's interval: the period that ends at a grid point is closed
  // by the sample just before it (the aligner closes its 0.1 s block on that sample too), and
  // its Heading goes out now, not one sample (1 ms at 1 kHz) later (issue 15, data age).
  const std::int64_t interval_end_ns = sample.t_ns + sample_interval_ns_;
  const bool heading_due = heading_pacer_.due(interval_end_ns);
  attitude_due_ =
      attitude_pacer_.due(interval_end_ns) || attitude_due_ || config_.attitude_rate_hz == 0.0;
  const bool health_due = health_pacer_.due(sample.t_ns);
  if (heading_due || after != before) publish_solution();
  if (navigation_pacer_ && navigation_pacer_->due(interval_end_ns)) publish_navigation();
  if (health_due) publish_health(gyrocompass_SOURCE_OK);
  if (imu_pacer_ && imu_pacer_->due(sample.t_ns)) {
    publisher_.publish(
        make_imu_sample(sample, config_.sensor_id, to_idl_time(stamp_clock_.host_ns(sample.t_ns))));
  }
  if (nmea_) {
    if (config_.latitude_deg != earth_rate_latitude_deg_) {
      earth_rate_latitude_deg_ = config_.latitude_deg;
      try {  // the latitude was validated (config, Position); keep the last rate if not
        omega_ie_n_rad_s_ =
            estimator::EarthModel(config_.latitude_deg, config_.height_m).omega_ie_n_rad_s();
      } catch (...) {  // NOLINT(bugprone-empty-catch): the sample loop never throws
      }
    }
    nmea_->update(sample.t_ns, runtime::to_nmea_fix(aligner_.solution(), omega_ie_n_rad_s_));
  }
}

RunSummary Component::run() {
  RunSummary summary;
  const std::int64_t health_period_ns = health_pacer_.period_ns();
  std::int64_t last_sample_steady_ns = steady_ns();
  std::int64_t last_stall_report_ns = last_sample_steady_ns;
  bool source_error = false;
  hal::ImuSample sample;
  inputs_->start();
  while (!stop_requested_.load(std::memory_order_relaxed)) {
    const hal::ReadStatus status = source_->read(sample, kReadTimeout);
    const std::int64_t now_ns = steady_ns();
    inputs_->poll(now_ns);  // Command, Position: dds_take at a low rate, never waits
    if (status == hal::ReadStatus::kSample) {
      on_sample(sample);
      last_sample_steady_ns = now_ns;
      source_error = false;
      continue;
    }
    if (status == hal::ReadStatus::kEndOfStream) {
      summary.end_of_stream = true;
      break;
    }
    if (status == hal::ReadStatus::kError) {
      source_error = true;
      note_source_error();
      // A failing source may return at once: do not spin.
      std::this_thread::sleep_for(kReadTimeout);
    }
    // Timeout or error: no data. Report health on the wall clock while the source stalls.
    const std::int64_t after_ns = steady_ns();
    if (after_ns - last_sample_steady_ns >= health_period_ns &&
        after_ns - last_stall_report_ns >= health_period_ns) {
      last_stall_report_ns = after_ns;
      publish_health(source_error ? gyrocompass_SOURCE_ERROR : gyrocompass_SOURCE_STALLED);
      if (stamp_clock_.anchored()) publish_solution(/*source_fault=*/true);
    }
  }

  // Final state: Heading, Attitude and Health once more, then give readers time to get them.
  final_publish_ = true;
  if (stamp_clock_.anchored()) publish_solution();
  publish_health(summary.end_of_stream ? gyrocompass_SOURCE_ENDED
                 : source_error        ? gyrocompass_SOURCE_ERROR
                                       : gyrocompass_SOURCE_OK);
  summary.readers_acked = publisher_.wait_for_acks(kFinalAckTimeout);
  summary.readers_acked = inputs_->wait_for_acks(kFinalAckTimeout) && summary.readers_acked;
  if (ros2_) {
    summary.readers_acked = ros2_->wait_for_acks(kFinalAckTimeout) && summary.readers_acked;
    spdlog::info("ROS 2 mirror: {} samples written, {} write errors", ros2_->published_count(),
                 ros2_->publish_errors());
  }

  summary.solution = aligner_.solution();
  summary.source_health = source_->health();
  summary.source_description = source_description_;
  summary.samples_total = samples_total_;
  summary.published_count = publisher_.published_count();
  summary.publish_errors = publisher_.publish_errors();
  console_->finish(summary_text(summary));
  return summary;
}

}  // namespace gyrocompass::component
