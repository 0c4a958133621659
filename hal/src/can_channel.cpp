#include "gyrocompass/hal/can_channel.hpp"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include "gyrocompass/hal/pacer.hpp"
#include "gyrocompass/hal/source_error.hpp"
#include "text_util.hpp"

namespace gyrocompass::hal {
namespace {

// Room for the largest record plus one byte, so that an oversized record is recognisable.
constexpr std::size_t kRecordBuffer = sizeof(canfd_frame) + 8;

std::int64_t steady_now_ns() noexcept {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

std::string hex_id(std::uint32_t id) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%03x", static_cast<unsigned>(id));
  return text;
}

can_filter filter_for(std::uint32_t id, bool extended) noexcept {
  can_filter filter{};
  filter.can_id = extended ? (id | CAN_EFF_FLAG) : id;
  filter.can_mask = (extended ? CAN_EFF_MASK : CAN_SFF_MASK) | CAN_EFF_FLAG | CAN_RTR_FLAG;
  return filter;
}

int open_can_socket(const CanChannelOptions& options) {
  const std::string& name = options.interface;
  const auto fail = [&name](int fd, const std::string& what) {
    if (fd >= 0) ::close(fd);
    throw SourceError("cannot open CAN interface '" + name + "': " + what);
  };
  if (name.empty() || name.size() >= IFNAMSIZ) {
    fail(-1, "an interface name has 1 to " + std::to_string(IFNAMSIZ - 1) + " characters");
  }
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC | SOCK_NONBLOCK, CAN_RAW);
  if (fd < 0) {
    const int error = errno;
    fail(-1, "SocketCAN unavailable (" + detail::errno_text(error) +
                 "; load the can and can_raw kernel modules)");
  }
  ifreq request{};
  std::memcpy(request.ifr_name, name.c_str(), name.size() + 1);
  if (::ioctl(fd, SIOCGIFINDEX, &request) != 0) {
    fail(fd, "no such interface (" + detail::errno_text(errno) + ")");
  }
  const int index = request.ifr_ifindex;

  if (options.fd) {
    if (::ioctl(fd, SIOCGIFMTU, &request) == 0 && request.ifr_mtu != static_cast<int>(CANFD_MTU)) {
      fail(fd, "the interface is not in CAN FD mode (MTU " + std::to_string(request.ifr_mtu) +
                   "); e.g. ip link set " + name +
                   " type can bitrate 1000000 dbitrate 5000000 fd on");
    }
    const int on = 1;
    if (::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) != 0) {
      fail(fd, "CAN FD frames not supported (" + detail::errno_text(errno) + ")");
    }
  }
  std::vector<can_filter> filters;
  const CanMappingConfig& mapping = options.mapping;
  if (mapping.mapping == CanMapping::kFloat) {
    for (const auto id : mapping.float_ids) filters.push_back(filter_for(id, mapping.extended));
  } else {
    filters.push_back(filter_for(mapping.id, mapping.extended));
  }
  if (::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(),
                   static_cast<socklen_t>(filters.size() * sizeof(can_filter))) != 0) {
    fail(fd, "setting the ID filter failed (" + detail::errno_text(errno) + ")");
  }
  const can_err_mask_t errors = CAN_ERR_MASK;
  if (::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errors, sizeof errors) != 0) {
    fail(fd, "subscribing to error frames failed (" + detail::errno_text(errno) + ")");
  }
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = index;
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    fail(fd, "bind failed (" + detail::errno_text(errno) + ")");
  }
  return fd;
}

int poll_timeout_ms(std::chrono::milliseconds timeout) noexcept {
  constexpr std::chrono::milliseconds kMax{1 << 30};
  return static_cast<int>(std::clamp(timeout, std::chrono::milliseconds(0), kMax).count());
}

}  // namespace

std::string can_error_class_text(std::uint32_t can_id) {
  struct Class {
    std::uint32_t bit;
    const char* name;
  };
  constexpr std::array<Class, 9> kClasses{{{CAN_ERR_BUSOFF, "bus-off"},
                                           {CAN_ERR_CRTL, "controller"},
                                           {CAN_ERR_PROT, "protocol violation"},
                                           {CAN_ERR_TRX, "transceiver"},
                                           {CAN_ERR_ACK, "no ACK"},
                                           {CAN_ERR_BUSERROR, "bus error"},
                                           {CAN_ERR_LOSTARB, "lost arbitration"},
                                           {CAN_ERR_TX_TIMEOUT, "TX timeout"},
                                           {CAN_ERR_RESTARTED, "restarted"}}};
  std::string text;
  for (const auto& c : kClasses) {
    if ((can_id & c.bit) != 0) text += (text.empty() ? "" : "+") + std::string(c.name);
  }
  return text.empty() ? "unspecified" : text;
}

CanChannel::CanChannel(const CanChannelOptions& options)
    : options_(options), decoder_(options.mapping) {
  fd_ = open_can_socket(options);
  describe_channel();
}

CanChannel::CanChannel(int fd, const CanChannelOptions& options)
    : fd_(fd), options_(options), decoder_(options.mapping) {
  if (fd_ < 0) throw SourceError("CanChannel: invalid descriptor for '" + options.interface + "'");
  describe_channel();
}

CanChannel::~CanChannel() {
  if (fd_ >= 0) ::close(fd_);
}

void CanChannel::describe_channel() {
  const CanMappingConfig& m = options_.mapping;
  description_ =
      "can '" + options_.interface + "' " + std::string(to_string(m.mapping)) + " mapping";
  if (m.mapping == CanMapping::kFloat) {
    description_ += " ids ";
    for (std::size_t i = 0; i < m.float_ids.size(); ++i) {
      description_ += (i > 0 ? "," : "") + hex_id(m.float_ids[i]);
    }
    description_ += m.byte_order == CanByteOrder::kBig ? " big-endian" : " little-endian";
  } else {
    description_ += " id " + hex_id(m.id);
  }
  if (m.extended) description_ += " (29-bit)";
  if (options_.fd) description_ += ", CAN FD";
}

void CanChannel::set_error(const char* what, int error) noexcept {
  try {
    last_error_ = "CAN interface '" + options_.interface + "': " + what +
                  (error != 0 ? ": " + detail::errno_text(error) : std::string());
  } catch (...) {
  }
}

std::size_t CanChannel::handle_record(const std::uint8_t* record, std::size_t size,
                                      std::uint8_t* out) noexcept {
  if (size != CAN_MTU && size != CANFD_MTU) {
    ++records_ignored_;
    return 0;
  }
  canfd_frame raw{};
  std::memcpy(&raw, record, size);
  if ((raw.can_id & CAN_ERR_FLAG) != 0) {
    ++error_frames_;
    try {
      std::string text = can_error_class_text(raw.can_id & CAN_ERR_MASK);
      const std::lock_guard lock(error_class_mutex_);
      error_class_ = std::move(text);
    } catch (...) {
    }
    return 0;
  }
  if ((raw.can_id & CAN_RTR_FLAG) != 0) {
    ++records_ignored_;
    return 0;
  }
  CanFrame frame;
  frame.extended = (raw.can_id & CAN_EFF_FLAG) != 0;
  frame.id = raw.can_id & (frame.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
  frame.fd = size == CANFD_MTU;
  const std::size_t max_len = frame.fd ? CANFD_MAX_DLEN : CAN_MAX_DLEN;
  if (raw.len > max_len) {
    ++records_ignored_;
    return 0;
  }
  frame.len = raw.len;
  std::memcpy(frame.data.data(), raw.data, raw.len);
  const auto* message = decoder_.push(frame);
  dropped_.store(decoder_.dropped(), std::memory_order_relaxed);
  ignored_.store(decoder_.ignored(), std::memory_order_relaxed);
  if (message == nullptr) return 0;
  std::memcpy(out, message->data(), message->size());
  return message->size();
}

ChannelRead CanChannel::read_some(std::span<std::uint8_t> buffer,
                                  std::chrono::milliseconds timeout) noexcept {
  if (buffer.size() < kFormatASize) return {ChannelStatus::kTimeout, 0};
  const auto deadline = Pacer::deadline_after(timeout);
  for (;;) {
    const auto left =
        std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd request{fd_, POLLIN, 0};
    const int ready = ::poll(&request, 1, poll_timeout_ms(left));
    if (ready < 0 && errno != EINTR) {
      set_error("poll", errno);
      return {ChannelStatus::kError, 0};
    }
    if (ready <= 0) {
      if (std::chrono::steady_clock::now() >= deadline) return {ChannelStatus::kTimeout, 0};
      continue;
    }
    const std::int64_t arrival_ns = steady_now_ns();
    std::size_t produced = 0;
    while (buffer.size() - produced >= kFormatASize) {
      std::array<std::uint8_t, kRecordBuffer> record{};
      iovec vector{record.data(), record.size()};
      msghdr message{};
      message.msg_iov = &vector;
      message.msg_iovlen = 1;
      const ssize_t got = ::recvmsg(fd_, &message, MSG_DONTWAIT);
      if (got < 0) {
        if (errno == EINTR) continue;
        if (errno == EAGAIN || errno == EWOULDBLOCK) break;
        const int error = errno;
        if (produced > 0) break;  // report the fault on the next call
        set_error(error == ENETDOWN ? "interface down" : "receive", error);
        return {ChannelStatus::kError, 0};
      }
      if (got == 0) {
        if (produced > 0) break;
        set_error("socket closed by the peer", 0);
        return {ChannelStatus::kError, 0};
      }
      if ((message.msg_flags & MSG_TRUNC) != 0) {
        ++records_ignored_;
        continue;
      }
      produced +=
          handle_record(record.data(), static_cast<std::size_t>(got), buffer.data() + produced);
    }
    if (produced > 0) return {ChannelStatus::kData, produced, arrival_ns};
    if ((request.revents & (POLLHUP | POLLERR)) != 0 && (request.revents & POLLIN) == 0) {
      set_error("hang-up", 0);
      return {ChannelStatus::kError, 0};
    }
    if (std::chrono::steady_clock::now() >= deadline) return {ChannelStatus::kTimeout, 0};
  }
}

void CanChannel::report_health(SourceHealth& health) const {
  health.can_error_frames += error_frames_.load(std::memory_order_relaxed);
  health.can_dropped_messages += dropped_.load(std::memory_order_relaxed);
  health.can_ignored_frames +=
      ignored_.load(std::memory_order_relaxed) + records_ignored_.load(std::memory_order_relaxed);
  const std::lock_guard lock(error_class_mutex_);
  if (!error_class_.empty()) health.can_last_error = error_class_;
}

}  // namespace gyrocompass::hal
