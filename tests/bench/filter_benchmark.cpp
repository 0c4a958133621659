// Cost of the alignment filter (FilterAligner) per sample, next to the static aligner in the
// same run: 60 s of 1 kHz samples, still and swaying, already in memory (no decode), so that
// the figures are the estimators' own. Counters: samples/s and x real time.

#include <benchmark/benchmark.h>

#include <vector>

#include "gyrocompass/estimator/alignment/filter_aligner.hpp"
#include "gyrocompass/estimator/alignment/static_aligner.hpp"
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

void static_aligner_still(benchmark::State& s) {
  run<est::StaticAligner, est::AlignerConfig>(s, false);
}
void filter_still(benchmark::State& s) { run<est::FilterAligner, est::FilterConfig>(s, false); }
void filter_sway(benchmark::State& s) { run<est::FilterAligner, est::FilterConfig>(s, true); }

BENCHMARK(static_aligner_still)->Unit(benchmark::kMillisecond);
BENCHMARK(filter_still)->Unit(benchmark::kMillisecond);
BENCHMARK(filter_sway)->Unit(benchmark::kMillisecond);

}  // namespace
