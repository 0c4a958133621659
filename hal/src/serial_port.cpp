#include "gyrocompass/hal/serial_port.hpp"

#include <fcntl.h>
#include <linux/serial.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <utility>

#include "gyrocompass/hal/pacer.hpp"
#include "gyrocompass/hal/source_error.hpp"
#include "text_util.hpp"

namespace gyrocompass::hal {
namespace {

struct BaudCode {
  std::uint32_t baud;
  speed_t code;
};
// Every B<n> of Linux termios except B0 (hang up).
constexpr std::array<BaudCode, 30> kBaudCodes{
    {{50, B50},           {75, B75},           {110, B110},         {134, B134},
     {150, B150},         {200, B200},         {300, B300},         {600, B600},
     {1200, B1200},       {1800, B1800},       {2400, B2400},       {4800, B4800},
     {9600, B9600},       {19200, B19200},     {38400, B38400},     {57600, B57600},
     {115200, B115200},   {230400, B230400},   {460800, B460800},   {500000, B500000},
     {576000, B576000},   {921600, B921600},   {1000000, B1000000}, {1152000, B1152000},
     {1500000, B1500000}, {2000000, B2000000}, {2500000, B2500000}, {3000000, B3000000},
     {3500000, B3500000}, {4000000, B4000000}}};

std::int64_t steady_now_ns() noexcept {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

int poll_timeout_ms(std::chrono::milliseconds timeout) noexcept {
  constexpr std::chrono::milliseconds kMax{1 << 30};
  return static_cast<int>(std::clamp(timeout, std::chrono::milliseconds(0), kMax).count());
}

}  // namespace

std::string termios_baud_rates_text() {
  std::string text;
  for (const auto& c : kBaudCodes) text += (text.empty() ? "" : ", ") + std::to_string(c.baud);
  return text;
}

SerialPort::SerialPort(std::string path, std::uint32_t baud) : path_(std::move(path)), baud_(baud) {
  const auto code = std::find_if(kBaudCodes.begin(), kBaudCodes.end(),
                                 [baud](const BaudCode& c) { return c.baud == baud; });
  if (code == kBaudCodes.end()) {
    throw SourceError("baud rate " + std::to_string(baud) + " for serial port '" + path_ +
                      "' is not one termios can set; allowed: " + termios_baud_rates_text());
  }
  const auto fail = [this](const std::string& what, int error) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    throw SourceError("cannot open serial port '" + path_ + "': " + what +
                      (error != 0 ? detail::errno_text(error) : std::string()));
  };
  fd_ = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) fail("", errno);
  if (::isatty(fd_) == 0) fail("not a terminal device", 0);

  termios tio{};
  if (::tcgetattr(fd_, &tio) != 0) fail("tcgetattr: ", errno);
  ::cfmakeraw(&tio);
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CSIZE | CRTSCTS);
  tio.c_cflag |= CS8 | CLOCAL | CREAD;
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  if (::cfsetispeed(&tio, code->code) != 0 || ::cfsetospeed(&tio, code->code) != 0) {
    fail("cfsetspeed: ", errno);
  }
  if (::tcsetattr(fd_, TCSANOW, &tio) != 0) fail("tcsetattr: ", errno);
  (void)::ioctl(fd_, TIOCEXCL);  // best effort: keeps other programs off the port
  request_low_latency();
  flush_input();
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

void SerialPort::request_low_latency() noexcept {
  try {
    serial_struct serial{};
    if (::ioctl(fd_, TIOCGSERIAL, &serial) != 0) {
      low_latency_text_ = "low latency unsupported (" + detail::errno_text(errno) + ")";
      return;
    }
    serial.flags |= ASYNC_LOW_LATENCY;
    if (::ioctl(fd_, TIOCSSERIAL, &serial) != 0) {
      low_latency_text_ = "low latency unsupported (" + detail::errno_text(errno) + ")";
      return;
    }
    low_latency_ = true;
    low_latency_text_ = "low latency on";
  } catch (...) {  // out of memory for the text: the port works anyway
  }
}

void SerialPort::flush_input() noexcept { (void)::tcflush(fd_, TCIFLUSH); }

void SerialPort::set_error(const char* what, int error) noexcept {
  try {
    last_error_ = "serial port '" + path_ + "': " + what +
                  (error != 0 ? ": " + detail::errno_text(error) : std::string());
  } catch (...) {
  }
}

ChannelRead SerialPort::read_some(std::span<std::uint8_t> buffer,
                                  std::chrono::milliseconds timeout) noexcept {
  if (buffer.empty()) return {ChannelStatus::kTimeout, 0};
  pollfd request{fd_, POLLIN, 0};
  const int ready = ::poll(&request, 1, poll_timeout_ms(timeout));
  if (ready < 0) {
    if (errno == EINTR) return {ChannelStatus::kTimeout, 0};
    set_error("poll", errno);
    return {ChannelStatus::kError, 0};
  }
  if (ready == 0) return {ChannelStatus::kTimeout, 0};
  const std::int64_t arrival_ns = steady_now_ns();
  if ((request.revents & POLLNVAL) != 0) {
    set_error("descriptor closed", 0);
    return {ChannelStatus::kError, 0};
  }
  // Read before looking at POLLHUP/POLLERR: bytes that arrived before a hang-up still count.
  for (;;) {
    const ssize_t got = ::read(fd_, buffer.data(), buffer.size());
    if (got > 0) return {ChannelStatus::kData, static_cast<std::size_t>(got), arrival_ns};
    if (got == 0) {
      set_error("device hung up (end of file)", 0);
      return {ChannelStatus::kError, 0};
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      if ((request.revents & (POLLHUP | POLLERR)) != 0) {
        set_error("device hung up", 0);
        return {ChannelStatus::kError, 0};
      }
      return {ChannelStatus::kTimeout, 0};
    }
    set_error("read", errno);
    return {ChannelStatus::kError, 0};
  }
}

std::optional<std::size_t> SerialPort::write_some(std::span<const std::uint8_t> bytes) noexcept {
  for (;;) {
    const ssize_t put = ::write(fd_, bytes.data(), bytes.size());
    if (put >= 0) return static_cast<std::size_t>(put);
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return 0;
    set_error("write", errno);
    return std::nullopt;
  }
}

bool SerialPort::write_all(std::span<const std::uint8_t> bytes,
                           std::chrono::milliseconds timeout) noexcept {
  const auto deadline = Pacer::deadline_after(timeout);
  while (!bytes.empty()) {
    const auto put = write_some(bytes);
    if (!put) return false;
    if (*put > 0) {
      bytes = bytes.subspan(*put);
      continue;
    }
    const auto left =
        std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      set_error("write timed out", 0);
      return false;
    }
    pollfd request{fd_, POLLOUT, 0};
    if (::poll(&request, 1, poll_timeout_ms(left)) < 0 && errno != EINTR) {
      set_error("poll", errno);
      return false;
    }
    if ((request.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0) {
      set_error("device hung up", 0);
      return false;
    }
  }
  return true;
}

std::string SerialPort::describe() const {
  return "serial '" + path_ + "' " + std::to_string(baud_) + " baud 8N1, " + low_latency_text_;
}

}  // namespace gyrocompass::hal
