// Topside receiver of the tether test: subscribes to Heading for a while and prints one JSON
// line: samples that arrived, their age (receive wall clock - stamp; both ends share the kernel
// clock in the test's namespaces) and those older than --stale-ms; with --max-age-ms, what the
// product's StaleFilter (a topside display's guard, stale_filter.hpp) dropped and passed; the
// 10 Hz slots delivered to the application of those due.
//
//   gyrocompass_tether_receiver --domain N --duration S --rate HZ --stale-ms MS [--tether]
//                               [--max-age-ms MS] [--topics Heading,Attitude,Health]
// Readers of Attitude and Health (as a topside display has) are created when --topics names
// them, so that the link carries the default topic set; their samples are only counted.
//
// Exit 0 when it ran (the test script judges the numbers), 2 on bad arguments.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/reader.hpp"
#include "gyrocompass/component/dds/topic.hpp"
#include "gyrocompass/component/dds_profile.hpp"
#include "gyrocompass/component/idl_time.hpp"
#include "gyrocompass/component/topic_qos.hpp"
#include "gyrocompass/component/topic_types.hpp"
#include "gyrocompass/runtime/stale_filter.hpp"
#include "gyrocompass/runtime/stamp_clock.hpp"

namespace {

struct Options {
  std::uint32_t domain = 0;
  double duration_s = 10.0;
  double rate_hz = 10.0;
  double stale_ms = 500.0;
  double max_age_ms = 0.0;  // StaleFilter limit; 0 = no filter
  bool tether = false;
  std::string topics = "Heading,Attitude,Health";
};

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--tether") {
      o.tether = true;
    } else if (a == "--domain" && has_value) {
      o.domain = static_cast<std::uint32_t>(std::strtoul(argv[++i], nullptr, 10));
    } else if (a == "--duration" && has_value) {
      o.duration_s = std::strtod(argv[++i], nullptr);
    } else if (a == "--rate" && has_value) {
      o.rate_hz = std::strtod(argv[++i], nullptr);
    } else if (a == "--topics" && has_value) {
      o.topics = argv[++i];
    } else if (a == "--stale-ms" && has_value) {
      o.stale_ms = std::strtod(argv[++i], nullptr);
    } else if (a == "--max-age-ms" && has_value) {
      o.max_age_ms = std::strtod(argv[++i], nullptr);
    } else {
      std::fprintf(stderr, "gyrocompass_tether_receiver: unknown or incomplete option %s\n",
                   a.c_str());
      return false;
    }
  }
  return o.duration_s > 0.0 && o.rate_hz > 0.0;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto index = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size()))) - 1;
  return v[std::min(index, v.size() - 1)];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace gyrocompass::component;
  using gyrocompass::runtime::StaleFilter;
  using gyrocompass::runtime::wall_clock_ns;
  Options o;
  if (!parse(argc, argv, o)) return 2;
  try {
    if (o.tether) select_dds_profile("tether");
    dds::Participant participant(o.domain);
    dds::Topic<gyrocompass_Heading> topic(participant, kHeadingTopic);
    dds::Reader<gyrocompass_Heading> reader(participant, topic, latest_value_reader_qos(256));
    std::optional<dds::Topic<gyrocompass_Attitude>> attitude_topic;
    std::optional<dds::Reader<gyrocompass_Attitude>> attitude;
    if (o.topics.find("Attitude") != std::string::npos) {
      attitude_topic.emplace(participant, kAttitudeTopic);
      attitude.emplace(participant, *attitude_topic, latest_value_reader_qos(256));
    }
    std::optional<dds::Topic<gyrocompass_Health>> health_topic;
    std::optional<dds::Reader<gyrocompass_Health>> health;
    if (o.topics.find("Health") != std::string::npos) {
      health_topic.emplace(participant, kHealthTopic);
      health.emplace(participant, *health_topic, status_reader_qos(16));
    }
    std::uint64_t attitude_received = 0;
    std::uint64_t health_received = 0;
    auto take_others = [&] {
      if (attitude) {
        attitude->take(
            [&](const gyrocompass_Attitude&, const dds_sample_info_t&) { ++attitude_received; });
      }
      if (health) {
        health->take(
            [&](const gyrocompass_Health&, const dds_sample_info_t&) { ++health_received; });
      }
    };

    const auto end = std::chrono::steady_clock::now() +
                     std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                         std::chrono::duration<double>(o.duration_s));
    std::vector<double> ages_ms;
    std::vector<std::int64_t> stamps_ns;
    std::vector<double> stale_at_s;  // when stale samples arrived, s after the first arrival
    std::int64_t first_arrival_stamp_ns = 0;
    std::uint64_t arrived = 0;
    std::uint64_t stale = 0;       // arrived older than --stale-ms
    std::uint64_t stale_used = 0;  // of those, passed to the application
    StaleFilter filter(std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::chrono::duration<double, std::milli>(o.max_age_ms)));
    std::uint64_t aligned = 0;
    while (std::chrono::steady_clock::now() < end) {
      take_others();
      if (!reader.wait(std::chrono::milliseconds(50))) continue;
      const std::int64_t now_ns = wall_clock_ns();
      reader.take([&](const gyrocompass_Heading& h, const dds_sample_info_t&) {
        const std::int64_t stamp_ns = from_idl_time(h.stamp);
        const double age_ms = static_cast<double>(now_ns - stamp_ns) / 1e6;
        if (arrived++ == 0) first_arrival_stamp_ns = stamp_ns;
        ages_ms.push_back(age_ms);
        const bool is_stale = age_ms > o.stale_ms;
        if (is_stale) {
          ++stale;
          stale_at_s.push_back(static_cast<double>(stamp_ns - first_arrival_stamp_ns) / 1e9);
        }
        if (!filter.accept(stamp_ns, now_ns)) return;
        if (is_stale) ++stale_used;
        stamps_ns.push_back(stamp_ns);
        if (h.state == gyrocompass_ALIGNED) ++aligned;
      });
    }
    // Delivery: the publish slots (multiples of the period after the first arrival's stamp) that
    // reached the application, over the slots from the first arrival to the last sample used
    // (so a sample the filter dropped counts as not delivered).
    const double period_ns = 1e9 / o.rate_hz;
    std::set<std::int64_t> slots;
    std::int64_t first = 0;
    std::int64_t last = 0;
    if (!stamps_ns.empty()) {
      first =
          std::min(first_arrival_stamp_ns, *std::min_element(stamps_ns.begin(), stamps_ns.end()));
      last = *std::max_element(stamps_ns.begin(), stamps_ns.end());
      for (const std::int64_t s : stamps_ns) {
        slots.insert(std::llround(static_cast<double>(s - first) / period_ns));
      }
    }
    const std::int64_t due =
        stamps_ns.empty() ? 0 : std::llround(static_cast<double>(last - first) / period_ns) + 1;
    const nlohmann::json out = {
        {"arrived", arrived},
        {"received", stamps_ns.size()},
        {"attitude_received", attitude_received},
        {"health_received", health_received},
        {"aligned", aligned},
        {"slots_delivered", slots.size()},
        {"slots_due", due},
        {"delivered_fraction",
         due > 0 ? static_cast<double>(slots.size()) / static_cast<double>(due) : 0.0},
        {"age_ms_median", percentile(ages_ms, 0.5)},
        {"age_ms_p95", percentile(ages_ms, 0.95)},
        {"age_ms_max", ages_ms.empty() ? 0.0 : *std::max_element(ages_ms.begin(), ages_ms.end())},
        {"stale", stale},
        {"stale_at_s", stale_at_s},
        {"stale_used", stale_used},
        {"max_age_ms", o.max_age_ms},
        {"filter_dropped", filter.dropped()},
        {"filter_from_future", filter.from_future()},
        {"stale_ms", o.stale_ms}};
    std::puts(out.dump().c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gyrocompass_tether_receiver: error: %s\n", e.what());
    return 1;
  }
}
