// Allan deviation of a 3-hour 1 kHz recording (10.8 M samples, six axes) in bounded memory
// (docs/performance.md). A separate executable, so that the peak RSS it reports belongs to the
// Allan path alone.
//
//   allan_accumulator/N   AllanAccumulator::add on N precomputed-free samples (white noise drawn
//                         per sample, its cost measured apart in noise_only/N): the pure cost
//   allan_sim_3h          SimSampleSource (3 h KVH 1750) -> tools::run_allan: what
//                         `gyrocompass allan` does minus the Format A decoding
//
// Counters: accumulator_KiB (state of the accumulator: the same for every N), peak_rss_MiB
// (process high-water mark after the run), samples_per_s.

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <array>
#include <random>

#include "gyrocompass/estimator/allan/allan_accumulator.hpp"
#include "gyrocompass/hal/sim/sim_sample_source.hpp"
#include "gyrocompass/tools/allan_run.hpp"

namespace {

namespace est = gyrocompass::estimator;

constexpr std::int64_t kThreeHours1kHz = 10'800'000;

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

void noise_only(benchmark::State& state) {
  const auto n = state.range(0);
  for (auto _ : state) {
    std::mt19937_64 rng(1);
    std::normal_distribution<double> n01;
    double sum = 0.0;
    for (std::int64_t k = 0; k < n; ++k) {
      for (int c = 0; c < 6; ++c) sum += n01(rng);
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * n), benchmark::Counter::kIsRate);
}

void allan_accumulator(benchmark::State& state) {
  const auto n = state.range(0);
  std::size_t memory = 0;
  for (auto _ : state) {
    std::mt19937_64 rng(1);
    std::normal_distribution<double> n01;
    est::AllanAccumulator allan(1e-3, 6);
    std::array<double, 6> v{};
    for (std::int64_t k = 0; k < n; ++k) {
      for (std::size_t c = 0; c < 6; ++c) v[c] = n01(rng);
      allan.add(v);
    }
    const auto curve = allan.curve();
    benchmark::DoNotOptimize(curve.back().adev[0]);
    memory = allan.memory_bytes();
  }
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * n), benchmark::Counter::kIsRate);
  state.counters["accumulator_KiB"] = static_cast<double>(memory) / 1024.0;
  state.counters["peak_rss_MiB"] = peak_rss_mib();
}

void allan_sim_3h(benchmark::State& state) {
  std::size_t memory = 0;
  for (auto _ : state) {
    gyrocompass::hal::sim::SimConfig config;
    config.duration_s = static_cast<double>(kThreeHours1kHz) / 1000.0;
    gyrocompass::hal::sim::SimSampleSource source(config);
    const auto run = gyrocompass::tools::run_allan(source);
    benchmark::DoNotOptimize(run.gyro_arw_deg_sqrt_h);
    memory = run.memory_bytes;
  }
  state.counters["samples_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * kThreeHours1kHz), benchmark::Counter::kIsRate);
  state.counters["accumulator_KiB"] = static_cast<double>(memory) / 1024.0;
  state.counters["peak_rss_MiB"] = peak_rss_mib();
}

BENCHMARK(noise_only)->Arg(kThreeHours1kHz)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(allan_accumulator)
    ->Arg(kThreeHours1kHz / 10)
    ->Arg(kThreeHours1kHz)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(allan_sim_3h)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
