#include "gyrocompass/component/input_controller.hpp"

#include <spdlog/spdlog.h>

#include <exception>
#include <utility>

#include "gyrocompass/common/units.hpp"
#include "gyrocompass/component/idl_time.hpp"
#include "gyrocompass/estimator/earth_model.hpp"
#include "gyrocompass/runtime/stamp_clock.hpp"

namespace gyrocompass::component {

namespace {

const char* topic_name(InputEvent::Topic topic) noexcept {
  switch (topic) {
    case InputEvent::Topic::kCommand:
      return "Command";
    case InputEvent::Topic::kPosition:
      return "Position";
    case InputEvent::Topic::kVelocity:
      return "Velocity";
    case InputEvent::Topic::kDepth:
      return "Depth";
  }
  return "?";
}

}  // namespace

InputController::InputController(const dds::Participant& participant, AlignmentControl control,
                                 const runtime::StampClock& stamp_clock)
    : control_(control),
      stamp_clock_(stamp_clock),
      writer_(participant),
      subscriber_(participant, control.config().sensor_id),
      calibration_(calibration_from_config(control.config())) {
  events_.reserve(4 * dds::Reader<gyrocompass_Command>::kMaxBatch);
  campaign_prompt_ = "no campaign";
}

void InputController::use_calibration(const CalibrationRecord& record) {
  calibration_ = record;
  control_.set_biases(calibration_.gyro_bias_rad_s, calibration_.accel_bias_m_s2);
  rebuild_aligner();
  if (started_) publish_calibration();
}

void InputController::rebuild_aligner() noexcept {
  try {
    control_.rebuild_aligner();
    if (north_finding_ && !north_finding_->prompt().done) {
      north_finding_->cancel();
      spdlog::info("north finding cancelled: the aligner was rebuilt with new biases");
    }
  } catch (const std::exception& e) {
    // The biases were range-checked (config, calibration file, calibrate_biases); keep going
    // with the old aligner rather than stopping the loop.
    spdlog::error("new biases not applied: {}", e.what());
  }
}

void InputController::publish_calibration() noexcept {
  if (calibration_.computed_wall_ns == 0) calibration_.computed_wall_ns = runtime::wall_clock_ns();
  const gyrocompass_Calibration msg = make_calibration(calibration_, control_.config().sensor_id,
                                                       to_idl_time(calibration_.computed_wall_ns));
  if (!writer_.publish(msg)) spdlog::warn("{}", writer_.last_error());
}

void InputController::start() noexcept {
  started_ = true;
  publish_calibration();
}

void InputController::poll(std::int64_t steady_ns) noexcept {
  if (steady_ns - last_poll_ns_ < std::chrono::nanoseconds(kPollPeriod).count()) return;
  last_poll_ns_ = steady_ns;
  events_.clear();
  subscriber_.poll(events_);
  for (const InputEvent& event : events_) handle(event);
}

void InputController::reject(const InputEvent& event) noexcept {
  switch (event.topic) {
    case InputEvent::Topic::kCommand:
      ++commands_rejected_;
      break;
    case InputEvent::Topic::kPosition:
      ++positions_rejected_;
      break;
    case InputEvent::Topic::kVelocity:
      ++velocities_rejected_;
      break;
    case InputEvent::Topic::kDepth:
      ++depths_rejected_;
      break;
  }
  try {
    last_rejection_ = std::string(topic_name(event.topic)) + " rejected: " + event.reason;
  } catch (...) {
    // Out of memory for the text: the counter still says it.
  }
  const std::int64_t period_ns = std::chrono::nanoseconds(kRejectionLogPeriod).count();
  if (rejection_logged_ && last_poll_ns_ - last_rejection_log_ns_ < period_ns) {
    ++rejections_not_logged_;
    return;
  }
  if (rejections_not_logged_ > 0) {
    spdlog::warn("{} (and {} more input(s) rejected since the last such line)", last_rejection_,
                 rejections_not_logged_);
  } else {
    spdlog::warn("{}", last_rejection_);
  }
  rejection_logged_ = true;
  last_rejection_log_ns_ = last_poll_ns_;
  rejections_not_logged_ = 0;
}

void InputController::set_position(const PositionFix& fix) noexcept {
  try {
    control_.set_site(fix.latitude_deg, fix.height_m);
  } catch (const std::exception& e) {
    // validate_position_fix() keeps the values inside EarthModel's ranges; should it not,
    // the position is not used.
    spdlog::error("position not applied: {}", e.what());
    return;
  }
  spdlog::info(
      "position from {}: latitude {} deg, longitude {} deg, height {} m (gravity {:.6f} "
      "m/s^2)",
      fix.source.empty() ? "?" : fix.source, fix.latitude_deg, fix.longitude_deg, fix.height_m,
      control_.aligner().earth().gravity_m_s2());
}

void InputController::handle(const InputEvent& event) noexcept {
  if (!event.ok) {
    reject(event);
    return;
  }
  switch (event.topic) {
    case InputEvent::Topic::kPosition:
      ++positions_accepted_;
      set_position(event.position);
      return;
    case InputEvent::Topic::kVelocity:
      handle_velocity(event);
      return;
    case InputEvent::Topic::kDepth:
      handle_depth(event);
      return;
    case InputEvent::Topic::kCommand:
      break;
  }
  const CommandRequest& command = event.command;
  spdlog::info("command {} (sequence {}, from {})", to_string(command.kind), command.sequence,
               command.issuer.empty() ? "?" : command.issuer);
  switch (command.kind) {
    case CommandKind::kStartAlignment:
      if (campaign_) {
        campaign_.reset();
        campaign_state_ = estimator::CampaignState::kFailed;
        campaign_prompt_ = "campaign cancelled by start_alignment";
        spdlog::info("{}", campaign_prompt_);
      }
      if (north_finding_) north_finding_->cancel();
      control_.restart_alignment();
      ++commands_accepted_;
      return;
    case CommandKind::kStartNorthFinding:
      start_north_finding(command);
      return;
    case CommandKind::kSetPosition:
      ++commands_accepted_;
      set_position(command.position);
      return;
    case CommandKind::kStartCalibration:
      start_campaign(command.poses);
      return;
  }
}

void InputController::start_north_finding(const CommandRequest& command) noexcept {
  const auto refuse = [this](const char* why) {
    try {
      reject(InputEvent::refused(InputEvent::Topic::kCommand,
                                 std::string("start_north_finding: ") + why));
    } catch (...) {
      ++commands_rejected_;
    }
  };
  if (control_.aligner().method() != estimator::AlignmentMethod::kFilter) {
    refuse("needs alignment.method filter (the method in use is triad)");
    return;
  }
  if (campaign_) {
    refuse("a calibration campaign is running");
    return;
  }
  try {
    north_finding_.emplace(
        estimator::NorthFindingPlan{.procedure = command.procedure, .hold_s = command.hold_s});
  } catch (const std::exception& e) {
    refuse(e.what());
    return;
  }
  ++commands_accepted_;
  // Nothing restarts: the guide starts at the current heading of the running filter.
  north_finding_->start(control_.aligner().solution().attitude.heading_rad);
  north_finding_block_t_ns_ = control_.aligner().solution().t_ns;
  north_finding_published_ = false;
  spdlog::info("north finding {} ({} s per position): {}", estimator::to_string(command.procedure),
               command.hold_s, north_finding_->prompt().text);
}

void InputController::after_alignment() noexcept {
  if (!north_finding_ || !north_finding_->prompt().active || north_finding_published_) return;
  const estimator::AlignmentSolution& solution = control_.aligner().solution();
  const estimator::FilterStatus* status = control_.aligner().filter_status();
  if (status == nullptr || solution.t_ns == north_finding_block_t_ns_) return;
  north_finding_block_t_ns_ = solution.t_ns;
  const std::uint32_t position = north_finding_->prompt().position;
  const bool was_holding = north_finding_->prompt().turn_deg == 0.0;
  north_finding_->update(status->motion, solution.attitude.heading_rad,
                         static_cast<double>(solution.t_ns) / common::kNsPerS);
  const estimator::NorthFindingPrompt& prompt = north_finding_->prompt();
  if (prompt.position != position || (prompt.turn_deg == 0.0) != was_holding) {
    spdlog::info("north finding: {}", prompt.text);
  }
  if (prompt.done) end_north_finding();
}

void InputController::end_north_finding() noexcept {
  const estimator::FilterStatus* status = control_.aligner().filter_status();
  if (status == nullptr) return;
  north_finding_published_ = true;
  CalibrationRecord record;
  record.gyro_bias_rad_s = status->gyro_bias_rad_s;
  record.gyro_bias_std_rad_s = status->gyro_bias_std_rad_s;
  record.accel_bias_m_s2 = status->accel_bias_m_s2;
  record.accel_bias_std_m_s2 = status->accel_bias_std_m_s2;
  try {
    record.method = "north-finding";
  } catch (...) {
    record.method.clear();
  }
  record.poses = north_finding_->prompt().positions;
  record.computed_wall_ns = runtime::wall_clock_ns();
  // The filter keeps its own estimate: the record says what it found, nothing is re-applied.
  calibration_ = std::move(record);
  publish_calibration();
  const Eigen::Vector3d bias_deg_h = status->gyro_bias_rad_s * common::kDegPerRad * 3600.0;
  spdlog::info("north finding done: heading {:.3f} deg, gyro bias [{:.4f}, {:.4f}, {:.4f}] deg/h",
               common::heading_rad_to_deg(control_.aligner().solution().attitude.heading_rad),
               bias_deg_h.x(), bias_deg_h.y(), bias_deg_h.z());
}

void InputController::start_campaign(std::uint32_t poses) noexcept {
  estimator::CampaignConfig campaign;
  campaign.poses_required = poses;
  campaign.detector.noise = control_.config().alignment.noise;
  campaign.calibration.noise = control_.config().alignment.noise;
  try {
    campaign_ =
        std::make_unique<estimator::CalibrationCampaign>(campaign, control_.aligner().earth());
  } catch (const std::exception& e) {
    try {
      reject(InputEvent::refused(InputEvent::Topic::kCommand,
                                 std::string("start_calibration: ") + e.what()));
    } catch (...) {
      ++commands_rejected_;
    }
    return;
  }
  ++commands_accepted_;
  if (north_finding_) north_finding_->cancel();
  campaign_state_ = campaign_->progress().state;
  poses_required_ = poses;
  poses_collected_ = 0;
  campaign_prompt_ = campaign_->progress().prompt;
  // The heading of a turning IMU means nothing: the aligner starts again after the campaign.
  control_.restart_alignment();
  spdlog::info("calibration campaign: {} poses; {}", poses, campaign_prompt_);
}

void InputController::end_campaign() noexcept {
  const estimator::CalibrationResult& result = campaign_->result();
  if (result.ok) {
    CalibrationRecord record;
    record.gyro_bias_rad_s = result.gyro_bias_rad_s;
    record.gyro_bias_std_rad_s = result.gyro_bias_std_rad_s;
    record.accel_bias_m_s2 = result.accel_bias_m_s2;
    record.accel_bias_std_m_s2 = result.accel_bias_std_m_s2;
    try {
      record.method = std::string("campaign ") + estimator::to_string(result.method);
    } catch (...) {
      record.method.clear();
    }
    record.poses = static_cast<std::uint32_t>(result.poses);
    record.computed_wall_ns = runtime::wall_clock_ns();
    calibration_ = std::move(record);
    control_.set_biases(calibration_.gyro_bias_rad_s, calibration_.accel_bias_m_s2);
    publish_calibration();
    spdlog::info("calibration campaign done: {}", campaign_prompt_);
  } else {
    spdlog::warn("calibration campaign failed: {}", campaign_prompt_);
  }
  campaign_.reset();
  // Resume north seeking, with the new biases when there are some.
  rebuild_aligner();
}

bool InputController::on_measurement(const estimator::ImuMeasurement& m) noexcept {
  if (!campaign_) return false;
  const bool ended = campaign_->add(m);
  const estimator::CampaignProgress& progress = campaign_->progress();
  poses_collected_ = static_cast<std::uint32_t>(progress.poses_collected);
  campaign_state_ = progress.state;
  if (progress.prompt != campaign_prompt_) {
    try {
      campaign_prompt_ = progress.prompt;
    } catch (...) {
      campaign_prompt_.clear();
    }
    // Printed when it changes: at most once per second of holding, and per pose.
    spdlog::info("calibration campaign: {}", campaign_prompt_);
  }
  if (ended) end_campaign();
  return true;
}

InputHealth InputController::health() const noexcept {
  const estimator::NavigationSolution* navigation = control_.aligner().navigation();
  return InputHealth{
      .commands_accepted = commands_accepted_,
      .commands_rejected = commands_rejected_,
      .positions_accepted = positions_accepted_,
      .positions_rejected = positions_rejected_,
      .last_rejection = &last_rejection_,
      .latitude_deg = control_.config().latitude_deg,
      .height_m = control_.config().height_m,
      .campaign_state = campaign_state_,
      .poses_collected = poses_collected_,
      .poses_required = poses_required_,
      .campaign_prompt = &campaign_prompt_,
      .alignment_method = estimator::to_string(control_.aligner().method()),
      .north_finding = north_finding_ ? &north_finding_->prompt().text : &no_north_finding_,
      .north_finding_progress = north_finding_ ? north_finding_->prompt().progress : 0.0,
      .velocities_accepted = velocities_accepted_,
      .velocities_rejected = velocities_rejected_,
      .depths_accepted = depths_accepted_,
      .depths_rejected = depths_rejected_,
      .velocity_filter = navigation != nullptr ? navigation->velocity : estimator::AidingCounters{},
      .depth_filter = navigation != nullptr ? navigation->depth : estimator::AidingCounters{}};
}

}  // namespace gyrocompass::component
