#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "gyrocompass/hal/byte_channel.hpp"

namespace gyrocompass::hal {

/// The line speeds termios can set (the B<n> constants of Linux), slowest first:
/// "50, 75, 110, ..., 115200, 230400, 460800, 500000, ..., 921600, ..., 4000000".
[[nodiscard]] std::string termios_baud_rates_text();

/// An open, configured serial port (RAII file descriptor): termios raw 8N1, no flow control
/// (RS-422 has none), receiver on, modem lines ignored (CLOCAL), exclusive use (TIOCEXCL), input
/// flushed at open; reads poll() with a timeout on a non-blocking descriptor. Low latency
/// (TIOCSSERIAL ASYNC_LOW_LATENCY, which also shortens an FTDI adapter's latency timer) is
/// requested; a driver without it (ENOTTY/EINVAL, e.g. a pty) is fine and is reported by
/// low_latency_text(), never logged.
/// Not thread-safe; the descriptor is closed by the destructor.
class SerialPort {
 public:
  /// Opens `path` at `baud`, any rate termios can set (the device's own list, e.g. the KVH 1750's
  /// or NMEA 0183's, is the caller's to check). Throws SourceError naming the path and the
  /// reason ("cannot open serial port '/dev/ttyUSB0': No such file or directory", "... is not a
  /// terminal"), or the baud rate and termios_baud_rates_text().
  SerialPort(std::string path, std::uint32_t baud);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  /// kData (host_time_ns set), kTimeout, or kError when the device is gone: hang-up
  /// (POLLHUP/POLLERR), EIO, end of file (read 0 on a tty = hang-up). Never throws.
  [[nodiscard]] ChannelRead read_some(std::span<std::uint8_t> buffer,
                                      std::chrono::milliseconds timeout) noexcept;
  /// One write() that never waits: the number of bytes the driver took (0 when its buffer is
  /// full), or nullopt on a fault (last_error set).
  [[nodiscard]] std::optional<std::size_t> write_some(std::span<const std::uint8_t> bytes) noexcept;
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
