#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gyrocompass/hal/byte_channel.hpp"
#include "gyrocompass/hal/kvh_bit.hpp"
#include "gyrocompass/hal/kvh_device_setup.hpp"
#include "gyrocompass/hal/serial_port.hpp"

namespace gyrocompass::hal {

/// ByteChannel over a serial port carrying a KVH 1750 Format A stream. The constructor opens the
/// port (SerialPort) and, if asked, runs the device setup / BIT query (run_kvh_setup); the
/// stream bytes left over from the setup are served first.
/// Faults (unplug, EIO, hang-up) are kError with last_error() naming the port; reopening is the
/// job of a ReconnectingChannel around it. read_some() from one thread; report_health() and
/// describe() from any (they read state fixed at construction).
class SerialChannel final : public ByteChannel {
 public:
  /// Throws SourceError (see SerialPort and run_kvh_setup).
  SerialChannel(std::string path, std::uint32_t baud, const KvhSetupRequest& setup = {});

  [[nodiscard]] ChannelRead read_some(std::span<std::uint8_t> buffer,
                                      std::chrono::milliseconds timeout) noexcept override;
  [[nodiscard]] std::string last_error() const override { return port_.last_error(); }
  /// "serial '/dev/ttyUSB0' 921600 baud 8N1, low latency on[, setup done][, BIT pass]".
  [[nodiscard]] std::string describe() const override { return description_; }
  /// The BIT result, when one was queried.
  void report_health(SourceHealth& health) const override;

  /// The BIT result (queried = false without ?BIT).
  [[nodiscard]] const KvhBitReport& bit() const noexcept { return bit_; }
  /// Format A messages dropped after the setup.
  [[nodiscard]] int frames_discarded() const noexcept { return frames_discarded_; }
  /// The port (low latency state, path, baud).
  [[nodiscard]] const SerialPort& port() const noexcept { return port_; }

 private:
  SerialPort port_;
  KvhBitReport bit_;
  int frames_discarded_ = 0;
  std::vector<std::uint8_t> leftover_;
  std::size_t leftover_offset_ = 0;
  std::int64_t leftover_arrival_ns_ = 0;
  std::string description_;
};

}  // namespace gyrocompass::hal
