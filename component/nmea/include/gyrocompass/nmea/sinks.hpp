#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "gyrocompass/hal/serial_port.hpp"
#include "gyrocompass/nmea/destination.hpp"

namespace gyrocompass::nmea {

/// Where sentences are written. write() never blocks: what the OS cannot take at once is
/// dropped (whole sentences only) and counted.
class Sink {
 public:
  virtual ~Sink() = default;
  Sink() = default;
  Sink(const Sink&) = delete;
  Sink& operator=(const Sink&) = delete;

  /// Writes one whole sentence; false when it was dropped (buffer full, error).
  virtual bool write(std::string_view sentence) noexcept = 0;
  [[nodiscard]] std::uint64_t written() const noexcept { return written_; }
  [[nodiscard]] std::uint64_t dropped() const noexcept { return dropped_; }
  /// The most recent OS error text, empty if none (the serial sink's names the port:
  /// "serial port '/dev/ttyS1': write: Input/output error").
  [[nodiscard]] const std::string& last_error() const noexcept { return last_error_; }

 protected:
  void count(bool ok) noexcept { ok ? ++written_ : ++dropped_; }
  void note_error(int errnum) noexcept;
  void note_error(const std::string& text) noexcept;

 private:
  std::uint64_t written_ = 0;
  std::uint64_t dropped_ = 0;
  std::string last_error_;
};

/// One datagram per sentence to HOST:PORT (IPv4), non-blocking socket (MSG_DONTWAIT).
class UdpSink final : public Sink {
 public:
  /// Resolves the host once. @throws std::runtime_error when it cannot be resolved or the socket
  /// cannot be created.
  UdpSink(const std::string& host, std::uint16_t port);
  ~UdpSink() override;
  bool write(std::string_view sentence) noexcept override;

 private:
  int fd_ = -1;
  std::uint32_t address_ = 0;  // network byte order
  std::uint16_t port_ = 0;     // network byte order
};

/// A hal::SerialPort (O_NONBLOCK, raw 8N1 at `baud`) written with write_some(), which never
/// waits. A sentence the driver takes only in part is finished before the next one is accepted;
/// while that rest is pending, new sentences are dropped, so the line never carries a broken
/// sentence.
class SerialSink final : public Sink {
 public:
  /// @throws std::runtime_error "NMEA serial: cannot open serial port '/dev/ttyS1': ..." when
  /// the device cannot be opened or configured (any termios baud rate; parse_destination keeps
  /// to NMEA's).
  SerialSink(const std::string& path, std::uint32_t baud);
  bool write(std::string_view sentence) noexcept override;

 private:
  /// Hands `bytes` to the port: the count it took now, or nullopt on a fault (noted).
  std::optional<std::size_t> put(std::string_view bytes) noexcept;
  bool flush_pending() noexcept;
  hal::SerialPort port_;
  std::string pending_;
};

/// The sink for a destination. @throws std::runtime_error as the constructors.
[[nodiscard]] std::unique_ptr<Sink> open_sink(const Destination& destination);

}  // namespace gyrocompass::nmea
