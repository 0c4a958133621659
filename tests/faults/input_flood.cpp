// A foreign Cyclone DDS writer flooding the Command and Position inputs of `gyrocompass run`
// with out-of-range and malformed samples (issue 15 item 5): unknown, empty, upper-case and
// control-character kind strings, huge strings (kind, issuer, procedure, source of up to
// 256 KiB), NaN and infinite numbers, out-of-range latitude/height/poses/hold_s. Every sample is
// addressed to the component (its sensor_id or "*") and every one must be refused.
//
// Usage: gyrocompass_input_flood DOMAIN SENSOR_ID SECONDS RATE_HZ
// Writes one Command and one Position per period for SECONDS after the first reader matched
// (10 s at most to match), then prints "written commands N positions M" and exits 0; exits 1
// on a write error or when no reader matched.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/qos.hpp"
#include "gyrocompass/component/dds/topic.hpp"
#include "gyrocompass/component/dds/writer.hpp"
#include "gyrocompass/component/topic_types.hpp"

namespace dds = gyrocompass::component::dds;
using Clock = std::chrono::steady_clock;

namespace {

struct BadCommand {
  std::string kind;
  double lat;
  double height;
  unsigned poses;
  std::string procedure;
  double hold_s;
};

char* chars(std::string& s) { return s.data(); }

template <typename T>
bool wait_for_reader(const dds::Writer<T>& writer, Clock::time_point until) {
  dds_publication_matched_status_t matched{};
  while (Clock::now() < until) {
    if (dds_get_publication_matched_status(writer.handle(), &matched) >= 0 &&
        matched.current_count > 0) {
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s DOMAIN SENSOR_ID SECONDS RATE_HZ\n", argv[0]);
    return 2;
  }
  const auto domain = static_cast<std::uint32_t>(std::strtoul(argv[1], nullptr, 10));
  std::string sensor_id = argv[2];
  const double seconds = std::strtod(argv[3], nullptr);
  const double rate_hz = std::strtod(argv[4], nullptr);
  if (!(seconds > 0.0) || !(rate_hz > 0.0 && rate_hz <= 100000.0)) return 2;

  const double nan = std::nan("");
  const double inf = INFINITY;
  std::vector<BadCommand> commands = {
      {"START_ALIGNMENT", 0, 0, 0, "", 0},
      {"", 0, 0, 0, "", 0},
      {"start_alignment ", 0, 0, 0, "", 0},
      {std::string("start_align\x01ment\x7f", 18), 0, 0, 0, "", 0},
      {std::string(256 * 1024, 'k'), 0, 0, 0, "", 0},
      {"set_position", nan, 0, 0, "", 0},
      {"set_position", 45.0, inf, 0, "", 0},
      {"set_position", 90.5, 0, 0, "", 0},
      {"set_position", -1e308, 0, 0, "", 0},
      {"start_calibration", 0, 0, 5, "", 0},
      {"start_calibration", 0, 0, 4000000000U, "", 0},
      {"start_north_finding", 0, 0, 0, std::string(100000, 'p'), 0},
      {"start_north_finding", 0, 0, 0, "two_position", nan},
      {"start_north_finding", 0, 0, 0, "four_position", 1e9},
  };
  struct BadPosition {
    double lat, lon, height;
    std::string source;
  };
  std::vector<BadPosition> positions = {
      {nan, 0, 0, "gnss"},
      {0, nan, 0, "gnss"},
      {0, 0, nan, "gnss"},
      {inf, 0, 0, "gnss"},
      {89.5, 0, 0, "gnss"},
      {-95, 0, 0, "gnss"},
      {10, 181, 0, "gnss"},
      {10, 0, 30000, "gnss"},
      {10, 0, -1e9, std::string(256 * 1024, 's')},
      {-inf, -inf, -inf, std::string("\x01\x02\x1b[2J", 7)},
  };
  std::string issuer = std::string(64 * 1024, 'i');
  std::string star = "*";

  try {
    const dds::Participant participant(domain);
    const dds::Topic<gyrocompass_Command> command_topic(participant,
                                                        gyrocompass::component::kCommandTopic);
    const dds::Topic<gyrocompass_Position> position_topic(participant,
                                                          gyrocompass::component::kPositionTopic);
    dds::Qos qos;
    qos.reliable(std::chrono::milliseconds(0)).keep_last(16).volatile_durability();
    dds::Writer<gyrocompass_Command> command_writer(participant, command_topic, qos);
    dds::Writer<gyrocompass_Position> position_writer(participant, position_topic, qos);
    const auto match_until = Clock::now() + std::chrono::seconds(10);
    if (!wait_for_reader(command_writer, match_until) ||
        !wait_for_reader(position_writer, match_until)) {
      std::fprintf(stderr, "input_flood: no reader of Command/Position on domain %u\n", domain);
      return 1;
    }
    const auto period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate_hz));
    const auto start = Clock::now();
    const auto end =
        start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    std::uint64_t written_commands = 0;
    std::uint64_t written_positions = 0;
    std::uint64_t write_errors = 0;
    auto next = start;
    for (std::uint64_t i = 0; Clock::now() < end; ++i) {
      BadCommand& c = commands[i % commands.size()];
      gyrocompass_Command cmd{};
      cmd.sensor_id = i % 3 == 0 ? chars(star) : chars(sensor_id);
      cmd.stamp = {static_cast<std::int32_t>(i / 1000), static_cast<std::uint32_t>(i % 1000)};
      cmd.command_seq = static_cast<std::uint32_t>(i);
      cmd.kind = chars(c.kind);
      cmd.latitude_deg = c.lat;
      cmd.longitude_deg = 0.0;
      cmd.height_m = c.height;
      cmd.poses = c.poses;
      cmd.issuer = i % 5 == 0 ? chars(issuer) : chars(star);
      cmd.procedure = chars(c.procedure);
      cmd.hold_s = c.hold_s;
      if (command_writer.write(cmd) >= 0) {
        ++written_commands;
      } else {
        ++write_errors;
      }
      BadPosition& p = positions[i % positions.size()];
      gyrocompass_Position pos{};
      pos.sensor_id = i % 4 == 0 ? chars(star) : chars(sensor_id);
      pos.latitude_deg = p.lat;
      pos.longitude_deg = p.lon;
      pos.height_m = p.height;
      pos.source = chars(p.source);
      if (position_writer.write(pos) >= 0) {
        ++written_positions;
      } else {
        ++write_errors;
      }
      next += period;
      std::this_thread::sleep_until(next);
    }
    std::printf("written commands %llu positions %llu errors %llu in %.1f s\n",
                static_cast<unsigned long long>(written_commands),
                static_cast<unsigned long long>(written_positions),
                static_cast<unsigned long long>(write_errors),
                std::chrono::duration<double>(Clock::now() - start).count());
    return write_errors == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "input_flood: %s\n", e.what());
    return 1;
  }
}
