#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/reader.hpp"
#include "gyrocompass/component/dds/topic.hpp"
#include "gyrocompass/component/dds_profile.hpp"
#include "gyrocompass/component/dds_security.hpp"
#include "gyrocompass/component/input_subscriber.hpp"
#include "gyrocompass/component/message_json.hpp"
#include "gyrocompass/component/message_table.hpp"
#include "gyrocompass/component/topic_qos.hpp"
#include "gyrocompass/component/topic_types.hpp"
#include "gyrocompass/config/config.hpp"
#include "gyrocompass/runtime/signal_stopper.hpp"
#include "gyrocompass/runtime/stale_filter.hpp"
#include "gyrocompass/runtime/stamp_clock.hpp"
#include "gyrocompass/runtime/stop_flag.hpp"

namespace gyrocompass::app {

namespace {

struct EchoLimits {
  std::uint64_t count;  // 0: unlimited
  double timeout_s;     // 0: none
  double max_age_ms;    // StaleFilter limit, 0: off
};

struct EchoOutput {
  std::vector<std::string> fields;  // empty: all
  bool table = false;
};

const std::vector<std::string>& topic_names() {
  static const std::vector<std::string> names = {"Heading",   "Attitude",    "Health",
                                                 "ImuSample", "Calibration", "Navigation",
                                                 "Velocity",  "Depth"};
  return names;
}

std::vector<std::string> fields_of(const std::string& topic) {
  using namespace gyrocompass::component;
  if (topic == "Heading") return topic_fields<gyrocompass_Heading>();
  if (topic == "Attitude") return topic_fields<gyrocompass_Attitude>();
  if (topic == "Health") return topic_fields<gyrocompass_Health>();
  if (topic == "ImuSample") return topic_fields<gyrocompass_ImuSample>();
  if (topic == "Navigation") return topic_fields<gyrocompass_Navigation>();
  if (topic == "Velocity") return topic_fields<gyrocompass_Velocity>();
  if (topic == "Depth") return topic_fields<gyrocompass_Depth>();
  return topic_fields<gyrocompass_Calibration>();
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

/// Prints every sample of topic `name` as one JSON line (or one table row) until `limits` or a
/// stop.
template <typename T>
int echo_topic(std::uint32_t domain_id, const char* name, const component::dds::Qos& qos,
               EchoLimits limits, const EchoOutput& output) {
  using Clock = std::chrono::steady_clock;
  constexpr std::chrono::milliseconds kPoll{100};
  component::dds::Participant participant(domain_id);
  component::dds::Topic<T> topic(participant, name);
  component::dds::Reader<T> reader(participant, topic, qos);
  runtime::StopFlag stop;
  const runtime::SignalStopper stopper(stop);

  const bool has_deadline = limits.timeout_s > 0.0;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(limits.timeout_s));
  runtime::StaleFilter filter(std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double, std::milli>(limits.max_age_ms)));
  const std::vector<std::string> columns =
      output.fields.empty() ? component::topic_fields<T>() : output.fields;
  const component::TableFormat table(columns);
  if (output.table) {
    std::fputs(table.header().c_str(), stdout);
    std::fputc('\n', stdout);
    std::fflush(stdout);
  }
  std::uint64_t received = 0;
  while (!stop.stop_requested() && (limits.count == 0 || received < limits.count)) {
    auto wait = std::chrono::duration_cast<std::chrono::nanoseconds>(kPoll);
    if (has_deadline) {
      const auto left = deadline - Clock::now();
      if (left <= Clock::duration::zero()) break;
      wait = std::min(wait, std::chrono::duration_cast<std::chrono::nanoseconds>(left));
    }
    if (!reader.wait(wait)) continue;
    const std::int64_t now_ns = runtime::wall_clock_ns();
    reader.take([&](const T& sample, const dds_sample_info_t& info) {
      if (limits.count != 0 && received >= limits.count) return;
      if (!filter.accept(info.source_timestamp, now_ns)) return;
      const nlohmann::json object = component::to_json(sample);
      const std::string line = output.table ? table.row(object)
                               : output.fields.empty()
                                   ? object.dump()
                                   : component::select_fields(object, output.fields).dump();
      std::fputs(line.c_str(), stdout);
      std::fputc('\n', stdout);
      std::fflush(stdout);
      ++received;
    });
  }
  if (filter.dropped() > 0 || filter.from_future() > 0) {
    std::fprintf(stderr,
                 "gyrocompass echo: dropped %llu sample(s) older than %.0f ms (oldest %.0f ms); "
                 "%llu stamped more than that ahead of this clock (clocks apart?)\n",
                 static_cast<unsigned long long>(filter.dropped()), limits.max_age_ms,
                 static_cast<double>(filter.oldest_dropped_age_ns()) / 1e6,
                 static_cast<unsigned long long>(filter.from_future()));
  }
  if (stop.stop_requested()) return 0;
  const bool enough = limits.count == 0 ? received > 0 : received >= limits.count;
  if (has_deadline && !enough) {
    throw std::runtime_error(
        limits.count == 0 ? fmt::format("no sample on topic {} (DDS domain {}) within {} s", name,
                                        domain_id, limits.timeout_s)
                          : fmt::format("{} of {} samples on topic {} (DDS domain {}) within {} s",
                                        received, limits.count, name, domain_id, limits.timeout_s));
  }
  return 0;
}

}  // namespace

EchoCommand::EchoCommand(CLI::App& parent) {
  command_ = parent.add_subcommand(
      "echo", "Subscribe to a gyrocompass topic and print one JSON line per sample");
  command_->add_option("--topic", topic_, "topic type to print (any case: heading, HEALTH)")
      ->transform(CLI::IsMember(topic_names(), CLI::ignore_case))
      ->capture_default_str();
  command_
      ->add_option("--fields", fields_,
                   "print only these top-level fields, in this order (comma-separated, e.g. "
                   "heading_deg,state); the names of each topic are in docs/topics.md")
      ->delimiter(',');
  command_
      ->add_option("--format", format_,
                   "json: one JSON object per line (for scripts); table: a header line and "
                   "aligned columns (for people)")
      ->transform(CLI::IsMember({"json", "table"}, CLI::ignore_case))
      ->capture_default_str();
  command_->add_option("--security", security_file_,
                       "join a secured domain: a YAML file with the security.* keys, the same "
                       "as `run --config` takes (scripts/make-security.sh NAME.yaml, "
                       "docs/security.md)");
  // Field names depend on the topic: checked once both are parsed, as a usage error.
  command_->parse_complete_callback([this] {
    if (fields_.empty()) return;
    const std::vector<std::string> allowed = fields_of(topic_);
    const std::vector<std::string> unknown = component::unknown_fields(fields_, allowed);
    if (!unknown.empty()) {
      throw CLI::ValidationError("--fields", "unknown field(s) " + joined(unknown) + " of " +
                                                 topic_ + "; allowed: " + joined(allowed));
    }
  });
  command_->add_option("--count", count_, "exit after N samples (0: no limit)")
      ->capture_default_str();
  command_
      ->add_option("--timeout", timeout_s_,
                   "give up after S seconds, exit 1 if fewer than --count (or no) samples "
                   "arrived (0: wait forever), [0, 604800]")
      ->check(CLI::Range(0.0, 604800.0))
      ->capture_default_str();
  command_->add_option("--domain", domain_id_, "DDS domain id, [0, 232]")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  command_
      ->add_option("--max-age-ms", max_age_ms_,
                   "drop samples whose source timestamp is older than this on the local wall "
                   "clock (needs synchronised clocks; DDS lifespan counts from reception, "
                   "docs/qos.md); 0: keep all; [0, 3600000]")
      ->check(CLI::Range(0.0, 3600000.0))
      ->capture_default_str();
  command_->add_flag("--tether", tether_,
                     "use the shipped tether DDS profile (peers from GYROCOMPASS_PEERS, "
                     "docs/tether.md)");
  command_->add_flag("--exclusive", exclusive_,
                     "Heading/Attitude: EXCLUSIVE ownership reader, to match gyrocompasses run "
                     "with dds.ownership=exclusive (docs/qos.md)");
}

int EchoCommand::execute() {
  using namespace gyrocompass::component;
  const EchoLimits limits{count_, timeout_s_, max_age_ms_};
  const EchoOutput output{.fields = fields_, .table = format_ == "table"};
  if (tether_) select_dds_profile(config::DdsProfile::kTether);
  if (!security_file_.empty()) {
    // The same security.* keys and the same CYCLONEDDS_URI fragment as `run`.
    const config::Config security_config = config::load_config(security_file_);
    if (!security_config.security.enabled) {
      throw config::ConfigError(security_file_ +
                                ": security.enabled is false; --security needs a file with "
                                "security.enabled: true and the six security files");
    }
    select_dds_security(security_config.security);
  }
  const Ownership ownership = exclusive_ ? Ownership::kExclusive : Ownership::kShared;
  if (topic_ == "Heading") {
    return echo_topic<gyrocompass_Heading>(domain_id_, kHeadingTopic,
                                           latest_value_reader_qos(16, ownership), limits, output);
  }
  if (topic_ == "Attitude") {
    return echo_topic<gyrocompass_Attitude>(domain_id_, kAttitudeTopic,
                                            latest_value_reader_qos(16, ownership), limits, output);
  }
  if (topic_ == "Health") {
    return echo_topic<gyrocompass_Health>(domain_id_, kHealthTopic, status_reader_qos(), limits,
                                          output);
  }
  if (topic_ == "ImuSample") {
    return echo_topic<gyrocompass_ImuSample>(domain_id_, kImuSampleTopic, sensor_stream_qos(),
                                             limits, output);
  }
  if (topic_ == "Navigation") {
    return echo_topic<gyrocompass_Navigation>(
        domain_id_, kNavigationTopic, latest_value_reader_qos(16, ownership), limits, output);
  }
  if (topic_ == "Velocity") {
    return echo_topic<gyrocompass_Velocity>(domain_id_, kVelocityTopic, aiding_reader_qos(), limits,
                                            output);
  }
  if (topic_ == "Depth") {
    return echo_topic<gyrocompass_Depth>(domain_id_, kDepthTopic, aiding_reader_qos(), limits,
                                         output);
  }
  return echo_topic<gyrocompass_Calibration>(domain_id_, kCalibrationTopic, status_reader_qos(),
                                             limits, output);
}

}  // namespace gyrocompass::app
