// The SocketCAN backend on a real virtual CAN interface. Needs root and the vcan module; where
// `ip link add type vcan` fails (as on this project's build machines) it reports itself skipped.
#include <gtest/gtest.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "frame_builder.hpp"
#include "gyrocompass/hal/can_encoding.hpp"
#include "gyrocompass/hal/can_source.hpp"
#include "io_test_support.hpp"

namespace gyrocompass::hal {
namespace {

using std::chrono::milliseconds;

/// The test's own interface, named after its process (at most 15 characters, IFNAMSIZ - 1): no
/// fixed host interface name, so the test never deletes or reuses one it did not make.
const std::string& interface_name() {
  static const std::string name = "gyvcan" + std::to_string(::getpid() % 1000000000);
  return name;
}
const char* const kInterface = interface_name().c_str();

/// Creates the vcan interface for the test and removes it afterwards.
class VcanInterface {
 public:
  VcanInterface() {
    const std::string name = kInterface;
    added_ = std::system(("ip link add dev " + name + " type vcan >/dev/null 2>&1").c_str()) == 0;
    ok_ = added_ &&
          std::system(("ip link set dev " + name + " mtu 72 >/dev/null 2>&1").c_str()) == 0 &&
          std::system(("ip link set up dev " + name + " >/dev/null 2>&1").c_str()) == 0;
  }
  ~VcanInterface() {
    if (added_)
      (void)std::system(
          (std::string("ip link del dev ") + kInterface + " >/dev/null 2>&1").c_str());
  }
  VcanInterface(const VcanInterface&) = delete;
  VcanInterface& operator=(const VcanInterface&) = delete;
  [[nodiscard]] bool ok() const { return ok_; }

 private:
  bool added_ = false;
  bool ok_ = false;
};

/// A CAN_RAW socket sending on the interface.
int open_sender() {
  const int fd = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (fd < 0) return -1;
  const int on = 1;
  (void)::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on);
  ifreq request{};
  std::strncpy(request.ifr_name, kInterface, IFNAMSIZ - 1);
  if (::ioctl(fd, SIOCGIFINDEX, &request) != 0) {
    ::close(fd);
    return -1;
  }
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = request.ifr_ifindex;
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

void send(int fd, const CanFrame& frame) {
  if (frame.fd) {
    canfd_frame raw{};
    raw.can_id = frame.id;
    raw.len = frame.len;
    std::memcpy(raw.data, frame.data.data(), frame.len);
    ASSERT_EQ(::write(fd, &raw, sizeof raw), static_cast<ssize_t>(sizeof raw));
  } else {
    can_frame raw{};
    raw.can_id = frame.id;
    raw.len = frame.len;
    std::memcpy(raw.data, frame.data.data(), frame.len);
    ASSERT_EQ(::write(fd, &raw, sizeof raw), static_cast<ssize_t>(sizeof raw));
  }
}

TEST(CanVcan, SequenceAndFdMappingsOnARealSocketCanInterface) {
  VcanInterface vcan;
  if (!vcan.ok()) {
    GTEST_SKIP() << "vcan unavailable: 'ip link add dev " << kInterface
                 << " type vcan' failed (no vcan kernel module or not root); the CAN backend is "
                    "covered through socket pairs in CanChannel.*";
  }
  const int sender = open_sender();
  ASSERT_GE(sender, 0) << "cannot open a CAN_RAW socket on " << kInterface;
  for (const char* mapping : {"seq", "fd"}) {
    SCOPED_TRACE(mapping);
    const auto options = can_options_from_uri(parse_source_uri(
        std::string("can://") + kInterface + "?mapping=" + mapping + "&clock=nominal"));
    auto source = open_can_source(options);
    for (int i = 0; i < 20; ++i) {
      const auto bytes = encode_format_a(test::make_frame(static_cast<std::uint8_t>(i)));
      if (options.channel.mapping.mapping == CanMapping::kFd) {
        send(sender, encode_can_fd(bytes, options.channel.mapping));
      } else {
        for (const auto& frame :
             encode_can_sequence(bytes, static_cast<std::uint8_t>(i), options.channel.mapping)) {
          send(sender, frame);
        }
      }
      CanFrame other;  // filtered out by the kernel
      other.id = 0x7FF;
      other.len = 8;
      send(sender, other);
    }
    const auto log = test::read_samples(*source, 20, milliseconds(2000));
    EXPECT_EQ(log.samples.size(), 20u);
    EXPECT_EQ(source->health().can_ignored_frames, 0u);
  }
  ::close(sender);
}

}  // namespace
}  // namespace gyrocompass::hal
