#include "send_command.hpp"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include "gyrocompass/component/aiding_validation.hpp"
#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/qos.hpp"
#include "gyrocompass/component/dds/topic.hpp"
#include "gyrocompass/component/dds/writer.hpp"
#include "gyrocompass/component/idl_time.hpp"
#include "gyrocompass/component/input_validation.hpp"
#include "gyrocompass/component/topic_types.hpp"
#include "gyrocompass/runtime/stamp_clock.hpp"

namespace gyrocompass::app {

namespace {

// Matches the component's RELIABLE, VOLATILE readers; never blocks longer than the ack wait.
component::dds::Qos input_writer_qos() {
  component::dds::Qos qos;
  qos.reliable(std::chrono::milliseconds(100)).keep_last(1).volatile_durability();
  return qos;
}

template <typename T>
int send_one(std::uint32_t domain_id, const char* topic_name, const T& msg, double timeout_s) {
  using namespace component;
  const dds::Participant participant(domain_id);
  const dds::Topic<T> topic(participant, topic_name);
  dds::Writer<T> writer(participant, topic, input_writer_qos());
  const auto timeout = std::chrono::duration<double>(timeout_s);
  const auto until = std::chrono::steady_clock::now() + timeout;
  dds_publication_matched_status_t matched{};
  while (std::chrono::steady_clock::now() < until) {
    if (dds_get_publication_matched_status(writer.handle(), &matched) >= 0 &&
        matched.current_count > 0) {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (matched.current_count == 0) {
    throw std::runtime_error(fmt::format("no gyrocompass reads {} on DDS domain {} (waited {} s)",
                                         topic_name, domain_id, timeout_s));
  }
  const dds_return_t rc = writer.write(msg, from_idl_time(msg.stamp));
  if (rc < 0)
    throw std::runtime_error(fmt::format("writing {}: {}", topic_name, dds_strretcode(rc)));
  if (writer.wait_for_acks(std::chrono::duration_cast<std::chrono::nanoseconds>(timeout)) !=
      DDS_RETCODE_OK) {
    throw std::runtime_error(fmt::format("{} not acknowledged within {} s", topic_name, timeout_s));
  }
  spdlog::info("sent {} to {} reader(s) on domain {}", topic_name, matched.current_count,
               domain_id);
  return 0;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

SendCommand::SendCommand(CLI::App& parent) {
  command_ = parent.add_subcommand(
      "send",
      "Send one Command, Position, Velocity (DVL ping) or Depth to running gyrocompasses "
      "(docs/topics.md)");
  command_->add_option("--topic", topic_, "Command, Position, Velocity or Depth")
      ->check(CLI::IsMember({"Command", "Position", "Velocity", "Depth"}))
      ->capture_default_str();
  command_
      ->add_option("--kind", kind_,
                   "Command kind (any case): start_alignment, start_calibration, set_position, "
                   "start_north_finding")
      ->transform([](std::string kind) {
        for (char& c : kind) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        return kind;
      });
  command_->add_option("--sensor-id", sensor_id_, "target gyrocompass, or * for all")
      ->capture_default_str();
  command_->add_option("--lat", latitude_deg_, "latitude [deg] (set_position, Position)");
  command_->add_option("--lon", longitude_deg_, "longitude [deg] (set_position, Position)");
  command_->add_option("--height", height_m_, "height above WGS84 [m] (set_position, Position)");
  command_->add_option("--poses", poses_, "start_calibration: poses, 0 = 12, else [6, 100]");
  command_
      ->add_option("--procedure", procedure_,
                   "start_north_finding: two_position, four_position or maytag (any case)")
      ->transform([](std::string p) {
        for (char& c : p) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        return p;
      })
      ->capture_default_str();
  command_->add_option("--hold", hold_s_,
                       "start_north_finding: still time per position [s], [10, 3600], 0 = 150");
  velocity_opt_ = command_
                      ->add_option("--velocity-dvl-m-s", velocity_dvl_m_s_,
                                   "Velocity: DVL velocity over ground x,y,z in the DVL frame "
                                   "[m/s], each in [-20, 20], |v| <= 20")
                      ->expected(3)
                      ->delimiter(',');
  sigma_m_s_opt_ = command_
                       ->add_option("--sigma-m-s", sigma_m_s_,
                                    "Velocity: 1-sigma [m/s], (0, 5]: one value for every axis or "
                                    "x,y,z")
                       ->expected(1, 3)
                       ->delimiter(',');
  command_->add_flag("--invalid", invalid_,
                     "Velocity, Depth: valid = false (no bottom lock; counted, not used; the "
                     "values may be left out)");
  depth_opt_ = command_->add_option("--depth-m", depth_m_,
                                    "Depth: depth below the surface, positive down [m], "
                                    "[-100, 12000]");
  sigma_m_opt_ = command_->add_option("--sigma-m", sigma_m_, "Depth: 1-sigma [m], (0, 100]");
  command_->add_option("--source", source_, "Position, Velocity, Depth: source (logged)")
      ->capture_default_str();
  command_->add_option("--issuer", issuer_, "Command.issuer")->capture_default_str();
  command_->add_option("--domain", domain_id_, "DDS domain id, [0, 232]")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  command_->add_option("--timeout", timeout_s_, "wait for a reader and its acknowledgement [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

void SendCommand::check_topic_options() const {
  const auto only_for = [&](const CLI::Option* option, const char* topic) {
    if (option->count() > 0 && topic_ != topic) {
      throw std::invalid_argument(fmt::format("{} is an option of --topic {}, not of --topic {}",
                                              option->get_name(), topic, topic_));
    }
  };
  only_for(velocity_opt_, "Velocity");
  only_for(sigma_m_s_opt_, "Velocity");
  only_for(depth_opt_, "Depth");
  only_for(sigma_m_opt_, "Depth");
  if (invalid_ && topic_ != "Velocity" && topic_ != "Depth") {
    throw std::invalid_argument("--invalid is an option of --topic Velocity or Depth");
  }
}

int SendCommand::send_velocity(std::int64_t stamp_ns) {
  using namespace component;
  // A valid ping needs its values; one flagged invalid is sent with NaN for what was left out.
  if (!invalid_ && velocity_opt_->count() == 0) {
    throw std::invalid_argument(
        "Velocity: --velocity-dvl-m-s x,y,z [m/s] is needed (or --invalid: no bottom lock)");
  }
  if (!invalid_ && sigma_m_s_opt_->count() == 0) {
    throw std::invalid_argument("Velocity: --sigma-m-s [m/s] is needed (one value or x,y,z)");
  }
  if (sigma_m_s_.size() == 2) {
    throw std::invalid_argument(
        "Velocity: --sigma-m-s takes one value (every axis) or three (x,y,z), not two");
  }
  gyrocompass_Velocity msg{};
  msg.sensor_id = sensor_id_.data();
  msg.stamp = to_idl_time(stamp_ns);
  msg.valid = !invalid_;
  for (std::size_t i = 0; i < 3; ++i) {
    msg.velocity_dvl_m_s[i] = velocity_dvl_m_s_.size() == 3 ? velocity_dvl_m_s_[i] : kNaN;
    msg.sigma_m_s[i] = sigma_m_s_.empty() ? kNaN : sigma_m_s_[sigma_m_s_.size() == 3 ? i : 0];
  }
  msg.source = source_.data();
  const auto v = validate_velocity(msg);
  if (!v.ok) throw std::invalid_argument("Velocity: " + v.reason);
  return send_one(domain_id_, kVelocityTopic, msg, timeout_s_);
}

int SendCommand::send_depth(std::int64_t stamp_ns) {
  using namespace component;
  if (!invalid_ && (depth_opt_->count() == 0 || sigma_m_opt_->count() == 0)) {
    throw std::invalid_argument("Depth: --depth-m [m] and --sigma-m [m] are needed (or --invalid)");
  }
  gyrocompass_Depth msg{};
  msg.sensor_id = sensor_id_.data();
  msg.stamp = to_idl_time(stamp_ns);
  msg.valid = !invalid_;
  msg.depth_m = depth_opt_->count() > 0 ? depth_m_ : kNaN;
  msg.sigma_m = sigma_m_opt_->count() > 0 ? sigma_m_ : kNaN;
  msg.source = source_.data();
  const auto v = validate_depth(msg);
  if (!v.ok) throw std::invalid_argument("Depth: " + v.reason);
  return send_one(domain_id_, kDepthTopic, msg, timeout_s_);
}

int SendCommand::execute() {
  using namespace component;
  check_topic_options();
  const std::int64_t now_ns = runtime::wall_clock_ns();
  if (topic_ == "Velocity") return send_velocity(now_ns);
  if (topic_ == "Depth") return send_depth(now_ns);
  const gyrocompass_Time stamp = to_idl_time(now_ns);
  if (topic_ == "Position") {
    gyrocompass_Position msg{};
    msg.sensor_id = sensor_id_.data();
    msg.stamp = stamp;
    msg.latitude_deg = latitude_deg_;
    msg.longitude_deg = longitude_deg_;
    msg.height_m = height_m_;
    msg.source = source_.data();
    const auto v = validate_position(msg);
    if (!v.ok) throw std::invalid_argument("Position: " + v.reason);
    return send_one(domain_id_, kPositionTopic, msg, timeout_s_);
  }
  gyrocompass_Command msg{};
  msg.sensor_id = sensor_id_.data();
  msg.stamp = stamp;
  msg.command_seq = 1;
  msg.kind = kind_.data();
  msg.latitude_deg = latitude_deg_;
  msg.longitude_deg = longitude_deg_;
  msg.height_m = height_m_;
  msg.poses = poses_;
  msg.issuer = issuer_.data();
  msg.procedure = procedure_.data();
  msg.hold_s = hold_s_;
  const auto v = validate_command(msg);
  if (!v.ok) throw std::invalid_argument("Command: " + v.reason);
  return send_one(domain_id_, kCommandTopic, msg, timeout_s_);
}

}  // namespace gyrocompass::app
