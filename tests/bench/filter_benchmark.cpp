// Cost of the alignment filter (FilterAligner) per sample, next to the static aligner in the
// same run: 60 s of 1 kHz samples, still and swaying, already in memory (no decode), so that
// the figures are the estimators' own; and navigation: 60 s of travel at 1 m/s with a turn,
// DVL pings at 5 Hz and depth at 10 Hz handed to the filter between the samples.
// Counters: samples/s and x real time.

#include <benchmark/benchmark.h>

#include <vector>

#include "gyrocompass/estimator/alignment/filter_aligner.hpp"
#include "gyrocompass/estimator/alignment/static_aligner.hpp"
#include "gyrocompass/hal/sim/depth_simulator.hpp"
#include "gyrocompass/hal/sim/dvl_simulator.hpp"
#include "gyrocompass/hal/sim/increment_generator.hpp"

namespace {

namespace est = gyrocompass::estimator;
namespace sim = gyrocompass::hal::sim;

constexpr double kDurationS = 60.0;
constexpr double kRateHz = 1000.0;

std::vector<est::ImuMeasurement> make_samples(bool swaying) {
  sim::Trajectory t;
  t.heading_deg = 123.4;
  if (swaying) {
    t.roll = {2.0, 7.0, 0.0};
    t.pitch = {1.0, 9.0, 30.0};
    t.yaw = {0.5, 15.0, 60.0};
    t.down = {0.3, 6.0, 0.0};
    t.lever_arm_b_m = Eigen::Vector3d(0.4, 0.3, -0.98);
  }
  sim::IncrementGenerator gen(t, 49.0, 0.0, kRateHz, sim::ImuErrorModel{});
  std::vector<est::ImuMeasurement> samples(static_cast<std::size_t>(kDurationS * kRateHz));
  for (auto& m : samples) {
    const auto inc = gen.next();
    m.t_ns = static_cast<std::int64_t>(inc.t_s * 1e9 + 0.5);
    m.gyro_rad_s = inc.dtheta_rad * kRateHz;
    m.accel_m_s2 = inc.dv_m_s * kRateHz;
  }
  return samples;
}

const std::vector<est::ImuMeasurement>& samples(bool swaying) {
  static const std::vector<est::ImuMeasurement> still = make_samples(false);
  static const std::vector<est::ImuMeasurement> sway = make_samples(true);
  return swaying ? sway : still;
}

void set_counters(benchmark::State& state, std::size_t n) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
  state.counters["x_real_time"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kDurationS, benchmark::Counter::kIsRate);
}

template <typename Aligner, typename Config>
void run(benchmark::State& state, bool swaying) {
  const auto& data = samples(swaying);
  for (auto _ : state) {
    Aligner aligner(Config{}, est::EarthModel(49.0, 0.0));
    for (const auto& m : data) aligner.add(m);
    benchmark::DoNotOptimize(aligner.solution().attitude.heading_rad);
  }
  set_counters(state, data.size());
}

// Travel: 1 m/s from the start, a 90-degree turn at 20 s; the aiding data in time order.
struct TravelData {
  std::vector<est::ImuMeasurement> imu;
  std::vector<est::VelocityMeasurement> dvl;  // dvl[k] goes in after imu sample dvl_at[k]
  std::vector<std::size_t> dvl_at;
  std::vector<est::DepthMeasurement> depth;
  std::vector<std::size_t> depth_at;
};

TravelData make_travel() {
  sim::Trajectory t;
  t.heading_deg = 30.0;
  t.speed_m_s = 1.0;
  t.maneuvers.push_back({20.0, 20.0, 90.0, 0.0, 0.0});
  sim::IncrementGenerator gen(t, 49.0, 0.0, kRateHz, sim::ImuErrorModel{});
  sim::DvlSimulator dvl(gen.model(), 49.0, 0.0, sim::DvlModel{}, 1);
  sim::DepthSimulator depth(gen.model(), 0.0, sim::DepthSensorModel{}, 1);
  TravelData d;
  d.imu.resize(static_cast<std::size_t>(kDurationS * kRateHz));
  sim::DvlSample ping = dvl.next();
  sim::DepthSample reading = depth.next();
  for (std::size_t i = 0; i < d.imu.size(); ++i) {
    const auto inc = gen.next();
    auto& m = d.imu[i];
    m.t_ns = static_cast<std::int64_t>(inc.t_s * 1e9 + 0.5);
    m.gyro_rad_s = inc.dtheta_rad * kRateHz;
    m.accel_m_s2 = inc.dv_m_s * kRateHz;
    for (; ping.t_s <= inc.t_s; ping = dvl.next()) {
      d.dvl.push_back({static_cast<std::int64_t>(ping.t_s * 1e9 + 0.5), ping.velocity_d_m_s,
                       Eigen::Vector3d::Constant(ping.sigma_m_s), ping.valid});
      d.dvl_at.push_back(i);
    }
    for (; reading.t_s <= inc.t_s; reading = depth.next()) {
      d.depth.push_back({static_cast<std::int64_t>(reading.t_s * 1e9 + 0.5), reading.depth_m,
                         reading.sigma_m, true});
      d.depth_at.push_back(i);
    }
  }
  return d;
}

void filter_travel_dvl(benchmark::State& state) {
  static const TravelData data = make_travel();
  for (auto _ : state) {
    est::FilterAligner filter(est::FilterConfig{}, est::EarthModel(49.0, 0.0));
    std::size_t k = 0;
    std::size_t j = 0;
    for (std::size_t i = 0; i < data.imu.size(); ++i) {
      filter.add(data.imu[i]);
      for (; k < data.dvl.size() && data.dvl_at[k] == i; ++k) filter.add_velocity(data.dvl[k]);
      for (; j < data.depth.size() && data.depth_at[j] == i; ++j) filter.add_depth(data.depth[j]);
    }
    benchmark::DoNotOptimize(filter.navigation().position_n_m.x());
  }
  set_counters(state, data.imu.size());
}

void static_aligner_still(benchmark::State& s) {
  run<est::StaticAligner, est::AlignerConfig>(s, false);
}
void filter_still(benchmark::State& s) { run<est::FilterAligner, est::FilterConfig>(s, false); }
void filter_sway(benchmark::State& s) { run<est::FilterAligner, est::FilterConfig>(s, true); }

BENCHMARK(static_aligner_still)->Unit(benchmark::kMillisecond);
BENCHMARK(filter_still)->Unit(benchmark::kMillisecond);
BENCHMARK(filter_sway)->Unit(benchmark::kMillisecond);
BENCHMARK(filter_travel_dvl)->Unit(benchmark::kMillisecond);

}  // namespace
