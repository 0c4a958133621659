#include "gyrocompass/nmea/sinks.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace gyrocompass::nmea {
namespace {

speed_t speed_of(std::uint32_t baud) {
  switch (baud) {
    case 4800:
      return B4800;
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    default:
      throw std::runtime_error("NMEA serial: unsupported baud rate " + std::to_string(baud));
  }
}

}  // namespace

void Sink::note_error(int errnum) noexcept {
  try {
    last_error_ = std::strerror(errnum);
  } catch (...) {  // NOLINT(bugprone-empty-catch): an allocation failure keeps the old text
  }
}

UdpSink::UdpSink(const std::string& host, std::uint16_t port) : port_(htons(port)) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const int rc = ::getaddrinfo(host.c_str(), nullptr, &hints, &found);
  if (rc != 0 || found == nullptr) {
    throw std::runtime_error("NMEA UDP: cannot resolve '" + host + "': " + ::gai_strerror(rc));
  }
  address_ = reinterpret_cast<const sockaddr_in*>(found->ai_addr)->sin_addr.s_addr;  // NOLINT
  ::freeaddrinfo(found);
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("NMEA UDP: socket: ") + std::strerror(errno));
  // Allow a broadcast destination (x.x.x.255) as vessel networks often use.
  const int yes = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_BROADCAST, &yes, sizeof yes);
}

UdpSink::~UdpSink() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpSink::write(std::string_view sentence) noexcept {
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = port_;
  to.sin_addr.s_addr = address_;
  const ssize_t n = ::sendto(fd_, sentence.data(), sentence.size(), MSG_DONTWAIT | MSG_NOSIGNAL,
                             reinterpret_cast<const sockaddr*>(&to), sizeof to);  // NOLINT
  const bool ok = n == static_cast<ssize_t>(sentence.size());
  if (!ok) note_error(n < 0 ? errno : EMSGSIZE);
  count(ok);
  return ok;
}

SerialSink::SerialSink(const std::string& path, std::uint32_t baud) {
  const speed_t speed = speed_of(baud);
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);  // NOLINT
  if (fd_ < 0) {
    throw std::runtime_error("NMEA serial: cannot open " + path + ": " + std::strerror(errno));
  }
  termios tio{};
  if (::tcgetattr(fd_, &tio) != 0) {
    const int err = errno;
    ::close(fd_);
    throw std::runtime_error("NMEA serial: " + path + " is not a terminal: " + std::strerror(err));
  }
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  ::cfsetispeed(&tio, speed);
  ::cfsetospeed(&tio, speed);
  if (::tcsetattr(fd_, TCSANOW, &tio) != 0) {
    const int err = errno;
    ::close(fd_);
    throw std::runtime_error("NMEA serial: cannot configure " + path + ": " + std::strerror(err));
  }
}

SerialSink::~SerialSink() {
  if (fd_ >= 0) ::close(fd_);
}

bool SerialSink::flush_pending() noexcept {
  while (!pending_.empty()) {
    const ssize_t n = ::write(fd_, pending_.data(), pending_.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno != EAGAIN && errno != EWOULDBLOCK) note_error(errno);
      return false;
    }
    pending_.erase(0, static_cast<std::size_t>(n));
  }
  return true;
}

bool SerialSink::write(std::string_view sentence) noexcept {
  if (!flush_pending()) {
    count(false);
    return false;
  }
  ssize_t n = 0;
  do {
    n = ::write(fd_, sentence.data(), sentence.size());
  } while (n < 0 && errno == EINTR);
  if (n < 0) {
    if (errno != EAGAIN && errno != EWOULDBLOCK) note_error(errno);
    count(false);
    return false;
  }
  if (static_cast<std::size_t>(n) < sentence.size()) {
    try {
      pending_.assign(sentence.substr(static_cast<std::size_t>(n)));  // finished by the next call
    } catch (...) {  // NOLINT(bugprone-empty-catch): out of memory; the line gets a broken sentence
    }
  }
  count(true);
  return true;
}

std::unique_ptr<Sink> open_sink(const Destination& destination) {
  if (destination.kind == Destination::Kind::kUdp) {
    return std::make_unique<UdpSink>(destination.host, destination.port);
  }
  return std::make_unique<SerialSink>(destination.path, destination.baud);
}

}  // namespace gyrocompass::nmea
