#include "gyrocompass/nmea/sinks.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::nmea {

void Sink::note_error(int errnum) noexcept {
  try {
    last_error_ = std::strerror(errnum);
  } catch (...) {  // NOLINT(bugprone-empty-catch): an allocation failure keeps the old text
  }
}

void Sink::note_error(const std::string& text) noexcept {
  try {
    last_error_ = text;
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

namespace {

hal::SerialPort open_port(const std::string& path, std::uint32_t baud) {
  try {
    return hal::SerialPort(path, baud);
  } catch (const hal::SourceError& e) {
    throw std::runtime_error(std::string("NMEA serial: ") + e.what());
  }
}

}  // namespace

SerialSink::SerialSink(const std::string& path, std::uint32_t baud)
    : port_(open_port(path, baud)) {}

std::optional<std::size_t> SerialSink::put(std::string_view bytes) noexcept {
  const auto taken = port_.write_some(
      {reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()});  // NOLINT
  if (!taken) note_error(port_.last_error());
  return taken;
}

bool SerialSink::flush_pending() noexcept {
  while (!pending_.empty()) {
    const auto n = put(pending_);
    if (!n || *n == 0) return false;
    pending_.erase(0, *n);
  }
  return true;
}

bool SerialSink::write(std::string_view sentence) noexcept {
  if (!flush_pending()) {
    count(false);
    return false;
  }
  const auto n = put(sentence);
  if (!n || *n == 0) {  // a fault, or the driver's buffer is full: the sentence is dropped
    count(false);
    return false;
  }
  if (*n < sentence.size()) {
    try {
      pending_.assign(sentence.substr(*n));  // finished by the next call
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
