// SocketCAN backend through an AF_UNIX SOCK_SEQPACKET socket pair carrying struct can_frame /
// canfd_frame records exactly as a CAN_RAW socket delivers them.
#include <gtest/gtest.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "frame_builder.hpp"
#include "gyrocompass/hal/can_encoding.hpp"
#include "gyrocompass/hal/can_source.hpp"
#include "io_test_support.hpp"

namespace gyrocompass::hal {
namespace {

using std::chrono::milliseconds;

/// The sending end of a socket pair: writes records like a CAN bus would deliver them.
class CanPeer {
 public:
  CanPeer() {
    int fds[2];
    if (::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, fds) != 0) std::abort();
    receiver_ = fds[0];
    sender_ = fds[1];
  }
  ~CanPeer() { close(); }
  CanPeer(const CanPeer&) = delete;
  CanPeer& operator=(const CanPeer&) = delete;
  /// The receiving end, for the channel (owned by it from then on).
  int take_receiver() {
    const int fd = receiver_;
    receiver_ = -1;
    return fd;
  }
  void send(const CanFrame& frame) {
    if (frame.fd) {
      canfd_frame raw{};
      raw.can_id = frame.id | (frame.extended ? CAN_EFF_FLAG : 0U);
      raw.len = frame.len;
      std::memcpy(raw.data, frame.data.data(), frame.len);
      send_bytes(&raw, sizeof raw);
    } else {
      can_frame raw{};
      raw.can_id = frame.id | (frame.extended ? CAN_EFF_FLAG : 0U);
      raw.len = frame.len;
      std::memcpy(raw.data, frame.data.data(), frame.len);
      send_bytes(&raw, sizeof raw);
    }
  }
  void send_error_frame(std::uint32_t classes) {
    can_frame raw{};
    raw.can_id = CAN_ERR_FLAG | classes;
    raw.len = CAN_ERR_DLC;
    send_bytes(&raw, sizeof raw);
  }
  /// Queues a record; flush() sends the queue from a thread (a socket pair holds only so many
  /// records, and the test thread is the reader).
  void send_bytes(const void* bytes, std::size_t size) {
    const auto* first = static_cast<const std::uint8_t*>(bytes);
    queue_.emplace_back(first, first + size);
  }
  void flush() {
    join();
    thread_ = std::thread([this, records = std::move(queue_)] {
      for (const auto& record : records) {
        if (::send(sender_, record.data(), record.size(), 0) !=
            static_cast<ssize_t>(record.size())) {
          failures_++;
        }
      }
    });
    queue_.clear();
  }
  void join() {
    if (thread_.joinable()) thread_.join();
  }
  [[nodiscard]] int failures() const { return failures_; }
  void close() {
    join();
    if (sender_ >= 0) ::close(sender_);
    if (receiver_ >= 0) ::close(receiver_);
    sender_ = receiver_ = -1;
  }

 private:
  int receiver_ = -1;
  int sender_ = -1;
  std::vector<std::vector<std::uint8_t>> queue_;
  std::thread thread_;
  std::atomic<int> failures_{0};
};

CanSourceOptions options_for(const std::string& uri) {
  return can_options_from_uri(parse_source_uri(uri));
}

TEST(CanChannel, FdFramesBecomeSamplesAndErrorFramesAreCounted) {
  // GIVEN 100 Format A messages in CAN FD frames, plus an error frame, an RTR frame, a frame of
  // another identifier and a record of a wrong size
  CanPeer peer;
  const auto options = options_for("can://can0?mapping=fd&clock=nominal");
  auto source = open_can_source(options, peer.take_receiver(), nullptr);
  for (int i = 0; i < 100; ++i) {
    peer.send(encode_can_fd(encode_format_a(test::make_frame(static_cast<std::uint8_t>(i))),
                            options.channel.mapping));
    if (i == 10) peer.send_error_frame(CAN_ERR_BUSOFF | CAN_ERR_CRTL);
    if (i == 20) {
      can_frame rtr{};
      rtr.can_id = kCanDefaultFdId | CAN_RTR_FLAG;
      peer.send_bytes(&rtr, sizeof rtr);
    }
    if (i == 30) {
      CanFrame other = encode_can_fd(encode_format_a(test::make_frame(0)), options.channel.mapping);
      other.id = 0x123;
      peer.send(other);
    }
    if (i == 40) {
      const std::array<std::uint8_t, 20> junk{};
      peer.send_bytes(junk.data(), junk.size());
    }
  }
  peer.flush();
  // WHEN read
  const auto log = test::read_samples(*source, 100, milliseconds(3000));
  peer.join();
  EXPECT_EQ(peer.failures(), 0);
  // THEN all 100 arrive in order with their values
  ASSERT_EQ(log.samples.size(), 100u);
  for (int i = 0; i < 100; ++i) {
    const auto expected = test::make_frame(static_cast<std::uint8_t>(i));
    ASSERT_EQ(log.samples[static_cast<std::size_t>(i)].sequence, i);
    ASSERT_NEAR(log.samples[static_cast<std::size_t>(i)].gyro_rad_s[1],
                static_cast<double>(expected.gyro[1]) * 1000.0, 1e-12);
  }
  const auto health = source->health();
  EXPECT_EQ(health.frames_ok, 100u);
  EXPECT_EQ(health.can_error_frames, 1u);
  EXPECT_EQ(health.can_last_error, "bus-off+controller");
  EXPECT_EQ(health.can_ignored_frames, 3u);  // RTR, other id, 20-byte record
  EXPECT_EQ(health.device_state, DeviceState::kConnected);
  EXPECT_EQ(source->describe(),
            "can 'can0' fd mapping id 0x0a0, CAN FD, reconnecting (backoff 100..5000 ms) @ 1000 "
            "Hz, delta, speed max");
}

TEST(CanChannel, ClassicSequenceWithALostFrameDropsOneMessage) {
  CanPeer peer;
  const auto options = options_for("can://can0?mapping=seq&id=0x300&clock=nominal");
  auto source = open_can_source(options, peer.take_receiver(), nullptr);
  for (int i = 0; i < 50; ++i) {
    const auto frames =
        encode_can_sequence(encode_format_a(test::make_frame(static_cast<std::uint8_t>(i))),
                            static_cast<std::uint8_t>(i), options.channel.mapping);
    for (std::size_t k = 0; k < frames.size(); ++k) {
      if (i == 25 && k == 2) continue;  // lost on the bus
      peer.send(frames[k]);
    }
  }
  peer.flush();
  const auto log = test::read_samples(*source, 49, milliseconds(3000));
  EXPECT_EQ(log.samples.size(), 49u);
  const auto health = source->health();
  EXPECT_EQ(health.frames_ok, 49u);
  EXPECT_EQ(health.can_dropped_messages, 1u);
  EXPECT_EQ(health.sequence_gaps, 1u);  // the decoder sees the missing sequence number
  EXPECT_EQ(health.crc_errors, 0u);     // nothing spliced reached it
}

TEST(CanChannel, FloatDialectBigEndianWithExtendedIds) {
  CanPeer peer;
  const auto options = options_for(
      "can://can0?mapping=float&ext=1&ids=0x18FF0001,0x18FF0002,0x18FF0003,0x18FF0004&"
      "endian=big&rate=100&clock=nominal");
  auto source = open_can_source(options, peer.take_receiver(), nullptr);
  for (int i = 0; i < 20; ++i) {
    CanFloatSample sample;
    sample.gyro_rad_s = {1e-5f * static_cast<float>(i), 2e-5f, 3e-5f};
    sample.accel_m_s2 = {0.0f, 0.0f, -9.81f};
    sample.sequence = static_cast<std::uint8_t>(i);
    sample.temperature_centi_c = 3550;
    for (const auto& frame : encode_can_float(sample, options.channel.mapping)) peer.send(frame);
  }
  peer.flush();
  const auto log = test::read_samples(*source, 20, milliseconds(3000));
  ASSERT_EQ(log.samples.size(), 20u);
  EXPECT_NEAR(log.samples[7].gyro_rad_s[0], 7e-5, 1e-11);
  EXPECT_NEAR(log.samples[7].accel_m_s2[2], -9.81, 1e-5);
  EXPECT_NEAR(log.samples[7].temperature_c, 35.5, 1e-9);
  EXPECT_EQ(log.samples[7].t_ns, 70'000'000);  // 100 Hz
}

TEST(CanChannel, ALostSocketIsReopened) {
  // GIVEN a bus that goes away (the peer closes) and comes back as a new socket
  CanPeer first;
  CanPeer second;
  const auto options =
      options_for("can://can0?mapping=fd&clock=nominal&backoff_min_ms=10&backoff_max_ms=20");
  int reopened = 0;
  auto source = open_can_source(options, first.take_receiver(), [&] {
    ++reopened;
    return second.take_receiver();
  });
  for (int i = 0; i < 10; ++i) {
    first.send(encode_can_fd(encode_format_a(test::make_frame(static_cast<std::uint8_t>(i))),
                             options.channel.mapping));
  }
  first.flush();
  ASSERT_EQ(test::read_samples(*source, 10, milliseconds(2000)).samples.size(), 10u);
  first.close();
  for (int i = 10; i < 20; ++i) {
    second.send(encode_can_fd(encode_format_a(test::make_frame(static_cast<std::uint8_t>(i))),
                              options.channel.mapping));
  }
  second.flush();
  const auto log = test::read_samples(*source, 10, milliseconds(2000));
  // THEN one error, one reopen, and the stream continues
  EXPECT_EQ(log.samples.size(), 10u);
  EXPECT_EQ(log.errors, 1);
  EXPECT_EQ(reopened, 1);
  const auto health = source->health();
  EXPECT_EQ(health.disconnects, 1u);
  EXPECT_EQ(health.reconnects, 1u);
  EXPECT_EQ(health.frames_ok, 20u);
  EXPECT_NE(health.last_error.find("socket closed by the peer"), std::string::npos);
}

}  // namespace
}  // namespace gyrocompass::hal
