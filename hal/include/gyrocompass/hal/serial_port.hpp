#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <span>
#include <string>

#include "gyrocompass/hal/byte_channel.hpp"

namespace gyrocompass::hal {

/// Baud rates a KVH 1750 can be set to (=BAUD), slowest first; the default is the last.
inline constexpr std::array<std::uint32_t, 8> kKvhBaudRates{9600,   19200,  38400,  57600,
                                                            115200, 230400, 460800, 921600};
inline constexpr std::uint32_t kDefaultBaud = 921600;

/// "9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600".
[[nodiscard]] std::string kvh_baud_rates_text();

/// An open, configured serial port (RAII file descriptor): termios raw 8N1, no flow control
/// (RS-422 has none), receiver on, modem lines ignored (CLOCAL), exclusive use (TIOCEXCL), input
/// flushed at open; reads poll() with a timeout on a non-blocking descriptor. Low latency
/// (TIOCSSERIAL ASYNC_LOW_LATENCY, which also shortens an FTDI adapter's latency timer) is
/// requested; a driver without it (ENOTTY/EINVAL, e.g. a pty) is fine and is reported by
/// low_latency_text(), never logged.
/// Not thread-safe; the descriptor is closed by the destructor.
class SerialPort {
 public:
  /// Opens `path` at `baud` (one of kKvhBaudRates). Throws SourceError naming the path and the
  /// reason ("cannot open serial port '/dev/ttyUSB0': No such file or directory", "... is not a
  /// terminal"), or the baud rate and the allowed list.
  SerialPort(std::string path, std::uint32_t baud);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  /// kData (host_time_ns set), kTimeout, or kError when the device is gone: hang-up
  /// (POLLHUP/POLLERR), EIO, end of file (read 0 on a tty = hang-up). Never throws.
  [[nodiscard]] ChannelRead read_some(std::span<std::uint8_t> buffer,
                                      std::chrono::milliseconds timeout) noexcept;
  /// Writes everything within `timeout`; false (last_error set) on a fault or timeout.
  [[nodiscard]] bool write_all(std::span<const std::uint8_t> bytes,
                               std::chrono::milliseconds timeout) noexcept;
  /// Discards bytes received and not yet read (tcflush TCIFLUSH).
  void flush_input() noexcept;

  /// The reason of the last kError / failed write_all, naming the port.
  [[nodiscard]] const std::string& last_error() const noexcept { return last_error_; }
  /// True when the driver accepted ASYNC_LOW_LATENCY.
  [[nodiscard]] bool low_latency() const noexcept { return low_latency_; }
  /// "low latency on" or "low latency unsupported (<reason>)".
  [[nodiscard]] const std::string& low_latency_text() const noexcept { return low_latency_text_; }
  /// "serial '/dev/ttyUSB0' 921600 baud 8N1, low latency on".
  [[nodiscard]] std::string describe() const;
  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  [[nodiscard]] std::uint32_t baud() const noexcept { return baud_; }

 private:
  void set_error(const char* what, int error) noexcept;
  void request_low_latency() noexcept;

  std::string path_;
  std::uint32_t baud_;
  int fd_ = -1;
  bool low_latency_ = false;
  std::string low_latency_text_;
  std::string last_error_;
};

}  // namespace gyrocompass::hal
