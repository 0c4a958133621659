#include "gyrocompass/hal/sim/depth_simulator.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <utility>

#include "setting_check.hpp"

namespace gyrocompass::hal::sim {
namespace {

constexpr std::uint64_t kDepthStream = 0xDE;

void check(const std::string& field, double value, const NumberRange& range) {
  check_setting("depth sensor", "depth_sensor." + field, value, range);
}

}  // namespace

void validate(const DepthSensorModel& depth) {
  check("rate_hz", depth.rate_hz, kDepthRateRange);
  check("noise_m", depth.noise_m, kDepthNoiseRange);
  check("bias_m", depth.bias_m, kDepthBiasRange);
  for (int i = 0; i < 3; ++i) {
    check("lever_arm_m[" + std::to_string(i) + "]", depth.lever_arm_b_m[i], kLeverArmRange);
  }
}

DepthSimulator::DepthSimulator(const TrajectoryModel& model, double height_m,
                               DepthSensorModel depth, std::uint64_t seed)
    : model_(model), height_m_(height_m), depth_(std::move(depth)) {
  validate(depth_);
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(kDepthStream)};
  rng_.seed(sequence);
}

DepthSample DepthSimulator::next() {
  DepthSample sample;
  sample.t_s = static_cast<double>(count_++) / depth_.rate_hz;
  const TrajectoryModel::State s = model_.at(sample.t_s);
  const double down_m = s.position_n_m.z() + (s.R_nb * depth_.lever_arm_b_m).z();
  sample.true_depth_m = down_m - height_m_;
  sample.sigma_m = depth_.noise_m;
  sample.depth_m = sample.true_depth_m + depth_.bias_m + depth_.noise_m * normal_(rng_);
  return sample;
}

std::uint64_t write_depth_csv(const std::string& path, DepthSimulator& depth, double duration_s) {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "w"),
                                                             &std::fclose);
  if (!file) throw SourceError("cannot write the depth file '" + path + "'");
  std::fputs("t_s,depth_m,sigma_m\n", file.get());
  const auto lines =
      static_cast<std::uint64_t>(std::floor(duration_s * depth.model().rate_hz + 1e-9)) + 1;
  for (std::uint64_t i = 0; i < lines; ++i) {
    const DepthSample s = depth.next();
    std::fprintf(file.get(), "%.6f,%.6f,%.6f\n", s.t_s, s.depth_m, s.sigma_m);
  }
  if (std::ferror(file.get()) != 0) {
    throw SourceError("error writing the depth file '" + path + "'");
  }
  return lines;
}

}  // namespace gyrocompass::hal::sim
