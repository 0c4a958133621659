#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "gyrocompass/hal/imu_source.hpp"
#include "gyrocompass/hal/sim/sim_config.hpp"
#include "gyrocompass/hal/sim/sim_frame_generator.hpp"

namespace gyrocompass::hal::sim {

/// The simulator without the byte path: the frames of SimFrameGenerator turned into ImuSamples
/// the way KvhDecoder turns decoded frames into samples (float32 fields, delta angle x rate_hz,
/// g x standard gravity, t_ns = round(index * 1e9 / rate_hz), sequence index mod 128), so the
/// numbers are those a decoder would produce, without the Format A encoding, CRC and parsing.
/// For tools and tests that need many samples fast and do not exercise the decoder (use
/// make_sim_source() for those that do). Never paced: config.speed is ignored.
class SimSampleSource final : public ImuSource {
 public:
  /// Throws SourceError if `config` is invalid.
  explicit SimSampleSource(const SimConfig& config);

  /// kSample until the configured frames are out, then kEndOfStream. Never blocks.
  [[nodiscard]] ReadStatus read(ImuSample& sample,
                                std::chrono::milliseconds timeout) noexcept override;
  [[nodiscard]] SourceHealth health() const override { return health_; }
  /// "sim samples (no byte path) heading 45 deg, ..." or "... 12 poses, 775 s".
  [[nodiscard]] std::string describe() const override;
  [[nodiscard]] double nominal_rate_hz() const noexcept override {
    return generator_.config().rate_hz;
  }

 private:
  SimFrameGenerator generator_;
  SourceHealth health_;
};

/// Short text naming a simulation: single pose "heading 45 deg, pitch 0 deg, roll 0 deg" or
/// "12 poses (60 s hold, 5 s transitions), 775 s", then latitude, noise, biases and seed.
[[nodiscard]] std::string describe_simulation(const SimConfig& config);

}  // namespace gyrocompass::hal::sim
