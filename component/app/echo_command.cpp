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
#include "gyrocompass/component/message_json.hpp"
#include "gyrocompass/component/topic_qos.hpp"
#include "gyrocompass/component/topic_types.hpp"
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

/// Prints every sample of topic `name` as one JSON line until `limits` or a stop.
template <typename T>
int echo_topic(std::uint32_t domain_id, const char* name, const component::dds::Qos& qos,
               EchoLimits limits) {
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
      const std::string line = component::to_json(sample).dump();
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
  command_->add_option("--topic", topic_, "topic type to print")
      ->check(CLI::IsMember({"Heading", "Attitude", "Health", "ImuSample", "Calibration"}))
      ->capture_default_str();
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
  if (tether_) select_dds_profile("tether");
  const Ownership ownership = exclusive_ ? Ownership::kExclusive : Ownership::kShared;
  if (topic_ == "Heading") {
    return echo_topic<gyrocompass_Heading>(domain_id_, kHeadingTopic,
                                           latest_value_reader_qos(16, ownership), limits);
  }
  if (topic_ == "Attitude") {
    return echo_topic<gyrocompass_Attitude>(domain_id_, kAttitudeTopic,
                                            latest_value_reader_qos(16, ownership), limits);
  }
  if (topic_ == "Health") {
    return echo_topic<gyrocompass_Health>(domain_id_, kHealthTopic, status_reader_qos(), limits);
  }
  if (topic_ == "ImuSample") {
    return echo_topic<gyrocompass_ImuSample>(domain_id_, kImuSampleTopic, sensor_stream_qos(),
                                             limits);
  }
  return echo_topic<gyrocompass_Calibration>(domain_id_, kCalibrationTopic, status_reader_qos(),
                                             limits);
}

}  // namespace gyrocompass::app
