#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gyrocompass/component/alignment_control.hpp"
#include "gyrocompass/component/calibration_record.hpp"
#include "gyrocompass/component/calibration_writer.hpp"
#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/input_health.hpp"
#include "gyrocompass/component/input_subscriber.hpp"
#include "gyrocompass/config/config.hpp"
#include "gyrocompass/estimator/alignment/aligner.hpp"
#include "gyrocompass/estimator/alignment/north_finding.hpp"
#include "gyrocompass/estimator/calibration/calibration_campaign.hpp"
#include "gyrocompass/runtime/stamp_clock.hpp"

namespace gyrocompass::component {

/// The inputs side of `gyrocompass run`: the Command, Position, Velocity and Depth readers, the
/// Calibration
/// writer and the calibration campaign. It changes the component only through the named
/// methods of AlignmentControl (site, biases, rebuild, restart, aiding). Everything called from the
/// sample loop is noexcept and never waits: the readers are polled with dds_take at kPollPeriod of
/// wall time.
class InputController {
 public:
  /// How often poll() takes from the readers (wall clock).
  static constexpr std::chrono::milliseconds kPollPeriod{100};

  /// @param control the component's configuration and aligner (owned by the Component, which
  ///                outlives this): re-positioned, given new biases and rebuilt, restarted,
  ///                given the Velocity/Depth inputs
  /// @param stamp_clock the component's device time <-> wall clock mapping (aiding stamps)
  /// @throws dds::Error when a DDS entity cannot be created.
  InputController(const dds::Participant& participant, AlignmentControl control,
                  const runtime::StampClock& stamp_clock);

  /// The calibration in use (e.g. from a calibration file); its biases replace the
  /// configuration's and the aligner is rebuilt. Published by start() or at once after it.
  void use_calibration(const CalibrationRecord& record);
  [[nodiscard]] const CalibrationRecord& calibration() const noexcept { return calibration_; }

  /// Publishes the calibration in use (once, at the start of the run).
  void start() noexcept;
  /// Takes and handles the inputs that arrived, when kPollPeriod passed since the last poll
  /// (`steady_ns`: steady clock now).
  void poll(std::int64_t steady_ns) noexcept;
  /// During a campaign the measurement goes to it (and true is returned: the aligner must not
  /// get it); else false.
  bool on_measurement(const estimator::ImuMeasurement& m) noexcept;

  /// After the aligner took a measurement: feeds a running north-finding guide with the
  /// filter's motion and heading once per closed block, and publishes the Calibration
  /// (method "north-finding") when the procedure is done.
  void after_alignment() noexcept;

  [[nodiscard]] InputHealth health() const noexcept;
  [[nodiscard]] std::uint64_t published_count() const noexcept { return writer_.published_count(); }
  [[nodiscard]] std::uint64_t publish_errors() const noexcept { return writer_.publish_errors(); }
  bool wait_for_acks(std::chrono::nanoseconds timeout) noexcept {
    return writer_.wait_for_acks(timeout);
  }

 private:
  void handle(const InputEvent& event) noexcept;
  void reject(const InputEvent& event) noexcept;
  void set_position(const PositionFix& fix) noexcept;
  void start_campaign(std::uint32_t poses) noexcept;
  void end_campaign() noexcept;
  void publish_calibration() noexcept;
  void rebuild_aligner() noexcept;
  void start_north_finding(const CommandRequest& command) noexcept;
  void end_north_finding() noexcept;
  // Velocity and Depth (aiding_input.cpp): mapped to device time and handed to the aligner.
  void handle_velocity(const InputEvent& event) noexcept;
  void handle_depth(const InputEvent& event) noexcept;
  /// Why an aiding input cannot be used now ("" when it can): triad, no IMU time yet.
  [[nodiscard]] const char* aiding_refusal() const noexcept;

  AlignmentControl control_;
  const runtime::StampClock& stamp_clock_;
  CalibrationWriter writer_;
  InputSubscriber subscriber_;
  CalibrationRecord calibration_;
  bool started_ = false;
  std::int64_t last_poll_ns_ = 0;
  std::vector<InputEvent> events_;
  std::unique_ptr<estimator::CalibrationCampaign> campaign_;
  estimator::CampaignState campaign_state_ = estimator::CampaignState::kIdle;
  std::uint32_t poses_collected_ = 0;
  std::uint32_t poses_required_ = 0;
  std::string campaign_prompt_;
  std::string last_rejection_;
  // Rejections are logged at most once per kRejectionLogPeriod (a flooding writer must not
  // flood the log too); the ones in between are counted and summed up in the next line.
  static constexpr std::chrono::seconds kRejectionLogPeriod{1};
  std::int64_t last_rejection_log_ns_ = 0;
  bool rejection_logged_ = false;
  std::uint64_t rejections_not_logged_ = 0;
  // Guided north finding (Command start_north_finding, filter only).
  std::optional<estimator::NorthFindingGuide> north_finding_;
  std::int64_t north_finding_block_t_ns_ = 0;  // solution time the guide saw last
  bool north_finding_published_ = false;       // the result went out on Calibration
  std::string no_north_finding_;               // "": Health's prompt without a procedure
  std::uint64_t commands_accepted_ = 0;
  std::uint64_t commands_rejected_ = 0;
  std::uint64_t positions_accepted_ = 0;
  std::uint64_t positions_rejected_ = 0;
  std::uint64_t velocities_accepted_ = 0;
  std::uint64_t velocities_rejected_ = 0;
  std::uint64_t depths_accepted_ = 0;
  std::uint64_t depths_rejected_ = 0;
};

}  // namespace gyrocompass::component
