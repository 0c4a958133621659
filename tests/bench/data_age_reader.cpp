// Data age at a DDS reader (issue 15 item 2): subscribes to Heading, Attitude and ImuSample of a
// running `gyrocompass run` and records, per sample, the receive wall time minus the sample's
// stamp (the age a consumer sees: from the IMU sample that closes the period, through the
// component and the transport, to the reader's wake-up). Prints p50/p90/p99/max per topic, in
// ms. (The DDS source timestamp is the stamp itself, so it cannot split the age.)
// Run by scripts/bench-data-age.sh beside ddsperf; not a test (nothing is asserted).
//
// Usage: gyrocompass_data_age DOMAIN SECONDS [SKIP_SECONDS]
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/reader.hpp"
#include "gyrocompass/component/dds/topic.hpp"
#include "gyrocompass/component/idl_time.hpp"
#include "gyrocompass/component/topic_qos.hpp"
#include "gyrocompass/component/topic_types.hpp"
#include "gyrocompass/runtime/stamp_clock.hpp"

namespace component = gyrocompass::component;
namespace dds = gyrocompass::component::dds;
using Clock = std::chrono::steady_clock;

namespace {

struct Ages {
  std::vector<double> total_ms;  // receive - stamp
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(p / 100.0 * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

void print(const char* name, const std::vector<double>& v) {
  std::printf("  %-32s n %7zu  p50 %7.3f  p90 %7.3f  p99 %7.3f  max %8.3f ms\n", name, v.size(),
              percentile(v, 50), percentile(v, 90), percentile(v, 99),
              v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()));
}

template <typename T>
void read_topic(const dds::Participant& participant, const char* topic_name, const dds::Qos& qos,
                Clock::time_point record_from, Clock::time_point until, Ages& ages) {
  const dds::Topic<T> topic(participant, topic_name);
  dds::Reader<T> reader(participant, topic, qos);
  while (Clock::now() < until) {
    if (!reader.wait(std::chrono::milliseconds(100))) continue;
    const std::int64_t now_ns = gyrocompass::runtime::wall_clock_ns();
    const bool record = Clock::now() >= record_from;
    (void)reader.take([&](const T& s, const dds_sample_info_t& /*info*/) {
      if (!record) return;
      const std::int64_t stamp_ns = component::from_idl_time(s.stamp);
      ages.total_ms.push_back(static_cast<double>(now_ns - stamp_ns) * 1e-6);
    });
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s DOMAIN SECONDS [SKIP_SECONDS]\n", argv[0]);
    return 2;
  }
  const auto domain = static_cast<std::uint32_t>(std::strtoul(argv[1], nullptr, 10));
  const double seconds = std::strtod(argv[2], nullptr);
  const double skip = argc > 3 ? std::strtod(argv[3], nullptr) : 2.0;
  try {
    const dds::Participant participant(domain);
    const auto start = Clock::now();
    const auto from =
        start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(skip));
    const auto until =
        from + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    Ages heading;
    Ages attitude;
    Ages imu;
    std::thread t1([&] {
      read_topic<gyrocompass_Heading>(participant, component::kHeadingTopic,
                                      component::latest_value_reader_qos(), from, until, heading);
    });
    std::thread t2([&] {
      read_topic<gyrocompass_Attitude>(participant, component::kAttitudeTopic,
                                       component::latest_value_reader_qos(), from, until, attitude);
    });
    read_topic<gyrocompass_ImuSample>(participant, component::kImuSampleTopic,
                                      component::sensor_stream_qos(), from, until, imu);
    t1.join();
    t2.join();
    for (auto& [name, ages] :
         {std::pair<const char*, Ages*>{"Heading age (receive - stamp)", &heading},
          {"Attitude age", &attitude},
          {"ImuSample age", &imu}}) {
      print(name, ages->total_ms);
    }
    return heading.total_ms.empty() ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "data_age: %s\n", e.what());
    return 1;
  }
}
