// Throughput of the sample path on a KVH 1750 capture, next to the raw read speed of the same
// file measured in the same run (docs/performance.md). The capture (60 s at 1 kHz, 2.16 MB) is
// simulated into a temp file when the benchmark starts; nothing is committed.
//
//   raw_read          read(2) of the file in 64 KiB chunks: the I/O ceiling
//   decoder_memory    KvhDecoder on bytes already in memory: the pure decode cost
//   decode_file       open_source("file://...") -> ImuSample, everything the HAL does
//   decode_estimate   the same plus StaticAligner::add: the whole per-sample path of `run`
//   decode_file_batch      decode_file through ImuSource::read_batch (1024 samples a call)
//   decode_estimate_batch  decode_estimate through read_batch

#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "gyrocompass/estimator/alignment/static_aligner.hpp"
#include "gyrocompass/hal/kvh_decoder.hpp"
#include "gyrocompass/hal/open_source.hpp"
#include "gyrocompass/hal/sim/write_simulation.hpp"

namespace {

namespace hal = gyrocompass::hal;
namespace est = gyrocompass::estimator;

constexpr double kDurationS = 60.0;

const std::filesystem::path& capture_path() {
  static const std::filesystem::path path = [] {
    auto p = std::filesystem::temp_directory_path() /
             ("gyrocompass_bench_" + std::to_string(::getpid()) + ".kvh");
    hal::sim::SimConfig config;
    config.heading_deg = 123.4;
    config.duration_s = kDurationS;
    hal::sim::write_simulation(config, p, hal::RecordingFormat::kKvh);
    return p;
  }();
  return path;
}

std::uint64_t frames_in_capture() {
  return std::filesystem::file_size(capture_path()) / hal::kFormatASize;
}

void set_counters(benchmark::State& state, std::uint64_t frames_per_iteration) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * frames_per_iteration));
  state.SetBytesProcessed(
      static_cast<std::int64_t>(state.iterations() * frames_per_iteration * hal::kFormatASize));
  state.counters["frames_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * frames_per_iteration), benchmark::Counter::kIsRate);
}

void raw_read(benchmark::State& state) {
  std::vector<char> buffer(64 * 1024);
  for (auto _ : state) {
    const int fd = ::open(capture_path().c_str(), O_RDONLY | O_CLOEXEC);
    std::uint64_t total = 0;
    ssize_t n = 0;
    while ((n = ::read(fd, buffer.data(), buffer.size())) > 0)
      total += static_cast<std::uint64_t>(n);
    ::close(fd);
    benchmark::DoNotOptimize(total);
  }
  set_counters(state, frames_in_capture());
}

void decoder_memory(benchmark::State& state) {
  std::ifstream in(capture_path(), std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  for (auto _ : state) {
    hal::KvhDecoder decoder;
    hal::ImuSample sample;
    std::size_t offset = 0;
    double sum = 0.0;
    while (offset < bytes.size()) {
      offset += decoder.feed(std::span(bytes).subspan(offset));
      while (decoder.next(sample)) sum += sample.gyro_rad_s[0];
    }
    benchmark::DoNotOptimize(sum);
  }
  set_counters(state, frames_in_capture());
}

void decode_file(benchmark::State& state) {
  const std::string uri = "file://" + capture_path().string();
  for (auto _ : state) {
    auto source = hal::open_source(uri);
    hal::ImuSample sample;
    double sum = 0.0;
    while (source->read(sample, std::chrono::milliseconds(100)) == hal::ReadStatus::kSample) {
      sum += sample.gyro_rad_s[0];
    }
    benchmark::DoNotOptimize(sum);
  }
  set_counters(state, frames_in_capture());
}

void decode_estimate(benchmark::State& state) {
  const std::string uri = "file://" + capture_path().string();
  for (auto _ : state) {
    auto source = hal::open_source(uri);
    est::StaticAligner aligner(est::AlignerConfig{}, est::EarthModel(49.0, 0.0));
    hal::ImuSample sample;
    est::ImuMeasurement m;
    while (source->read(sample, std::chrono::milliseconds(100)) == hal::ReadStatus::kSample) {
      m.t_ns = sample.t_ns;
      m.gyro_rad_s = Eigen::Vector3d(sample.gyro_rad_s.data());
      m.accel_m_s2 = Eigen::Vector3d(sample.accel_m_s2.data());
      m.valid = sample.all_valid();
      aligner.add(m);
    }
    benchmark::DoNotOptimize(aligner.solution().attitude.heading_rad);
  }
  set_counters(state, frames_in_capture());
}

constexpr std::size_t kBatchSamples = 1024;

void decode_file_batch(benchmark::State& state) {
  const std::string uri = "file://" + capture_path().string();
  std::vector<hal::ImuSample> batch(kBatchSamples);
  for (auto _ : state) {
    auto source = hal::open_source(uri);
    double sum = 0.0;
    for (;;) {
      const hal::BatchRead got = source->read_batch(batch, std::chrono::milliseconds(100));
      for (std::size_t i = 0; i < got.count; ++i) sum += batch[i].gyro_rad_s[0];
      if (got.status != hal::ReadStatus::kSample && got.status != hal::ReadStatus::kTimeout) break;
    }
    benchmark::DoNotOptimize(sum);
  }
  set_counters(state, frames_in_capture());
}

void decode_estimate_batch(benchmark::State& state) {
  const std::string uri = "file://" + capture_path().string();
  std::vector<hal::ImuSample> batch(kBatchSamples);
  for (auto _ : state) {
    auto source = hal::open_source(uri);
    est::StaticAligner aligner(est::AlignerConfig{}, est::EarthModel(49.0, 0.0));
    est::ImuMeasurement m;
    for (;;) {
      const hal::BatchRead got = source->read_batch(batch, std::chrono::milliseconds(100));
      for (std::size_t i = 0; i < got.count; ++i) {
        const hal::ImuSample& sample = batch[i];
        m.t_ns = sample.t_ns;
        m.gyro_rad_s = Eigen::Vector3d(sample.gyro_rad_s.data());
        m.accel_m_s2 = Eigen::Vector3d(sample.accel_m_s2.data());
        m.valid = sample.all_valid();
        aligner.add(m);
      }
      if (got.status != hal::ReadStatus::kSample && got.status != hal::ReadStatus::kTimeout) break;
    }
    benchmark::DoNotOptimize(aligner.solution().attitude.heading_rad);
  }
  set_counters(state, frames_in_capture());
}

BENCHMARK(raw_read)->Unit(benchmark::kMillisecond);
BENCHMARK(decoder_memory)->Unit(benchmark::kMillisecond);
BENCHMARK(decode_file)->Unit(benchmark::kMillisecond);
BENCHMARK(decode_estimate)->Unit(benchmark::kMillisecond);
BENCHMARK(decode_file_batch)->Unit(benchmark::kMillisecond);
BENCHMARK(decode_estimate_batch)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ignored;
  std::filesystem::remove(capture_path(), ignored);
  return 0;
}
