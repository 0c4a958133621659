#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "gyrocompass/hal/byte_channel.hpp"
#include "gyrocompass/hal/kvh_format_a.hpp"
#include "gyrocompass/hal/sim/sim_config.hpp"
#include "gyrocompass/hal/sim/sim_frame_generator.hpp"

namespace gyrocompass::hal::sim {

/// ByteChannel emitting the simulator's Format A bytes, so a simulation goes through the same
/// KvhDecoder as a real device. Generates on demand (never blocks, ignores the timeout; pacing
/// is the reader's job); kEnd after the configured duration.
class SimChannel final : public ByteChannel {
 public:
  /// Throws SourceError if `config` is invalid.
  explicit SimChannel(const SimConfig& config);

  /// Fills `buffer` with as many bytes as fit (frames may be split across calls).
  [[nodiscard]] ChannelRead read_some(std::span<std::uint8_t> buffer,
                                      std::chrono::milliseconds timeout) noexcept override;
  /// Always empty: the simulator cannot fail after construction.
  [[nodiscard]] std::string last_error() const override { return {}; }
  /// "sim heading 45 deg, pitch 0 deg, roll 0 deg, lat 49 deg, height 0 m, ...".
  [[nodiscard]] std::string describe() const override;

  /// The validated configuration.
  [[nodiscard]] const SimConfig& config() const noexcept { return generator_.config(); }

 private:
  SimFrameGenerator generator_;
  std::array<std::uint8_t, kFormatASize> partial_{};
  std::size_t partial_offset_ = kFormatASize;  // bytes of partial_ already handed out
};

}  // namespace gyrocompass::hal::sim
