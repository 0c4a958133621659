// The FOG-grade CAN mappings that carry the KVH bytes: one CAN FD frame, or six classic frames.
#include "gyrocompass/hal/can_sequence_reassembler.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "frame_builder.hpp"
#include "gyrocompass/hal/can_encoding.hpp"
#include "gyrocompass/hal/can_format_a_decoder.hpp"
#include "gyrocompass/hal/kvh_decoder.hpp"

namespace gyrocompass::hal {
namespace {

CanMappingConfig sequence_mapping() {
  CanMappingConfig config;
  config.mapping = CanMapping::kSequence;
  config.id = kCanDefaultSequenceId;
  return config;
}

TEST(CanSequence, SixFramesCarryTheVendorPacketAndReassemble) {
  // GIVEN the vendor packet cut into the six frames of the sequence mapping, counter 5
  const auto frames = encode_can_sequence(test::kVendorPacket, 5, sequence_mapping());
  // THEN frames 0-4 carry 7 bytes (len 8), frame 5 the last byte (len 2), byte 0 = 5 << 3 | i
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].id, kCanDefaultSequenceId);
    EXPECT_FALSE(frames[i].fd);
    EXPECT_EQ(frames[i].len, i < 5 ? 8 : 2);
    EXPECT_EQ(frames[i].data[0], (5 << 3) | i);
  }
  EXPECT_EQ(frames[0].data[1], 0xFE);
  EXPECT_EQ(frames[5].data[1], 0xD8);  // the last CRC byte
  // WHEN reassembled
  CanSequenceReassembler reassembler;
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(reassembler.push(frames[i]), nullptr);
  const auto* message = reassembler.push(frames[5]);
  // THEN the 36 bytes are the packet, and they decode (CRC checked by the KVH decoder)
  ASSERT_NE(message, nullptr);
  EXPECT_TRUE(std::equal(message->begin(), message->end(), test::kVendorPacket.begin()));
  KvhDecoder decoder;
  (void)decoder.feed(*message);
  ImuSample sample;
  ASSERT_TRUE(decoder.next(sample));
  EXPECT_EQ(sample.sequence, 61);
  EXPECT_EQ(reassembler.messages(), 1u);
  EXPECT_EQ(reassembler.dropped(), 0u);
}

TEST(CanSequence, ALostFrameDropsTheMessageAndTheNextOneIsKept) {
  const auto a = encode_can_sequence(test::kVendorPacket, 1, sequence_mapping());
  const auto b = encode_can_sequence(test::kVendorPacket, 2, sequence_mapping());
  CanSequenceReassembler reassembler;
  // message a without its frame 3, then message b complete
  for (std::size_t i = 0; i < 6; ++i) {
    if (i != 3) {
      EXPECT_EQ(reassembler.push(a[i]), nullptr);
    }
  }
  const std::array<std::uint8_t, kFormatASize>* last = nullptr;
  for (const auto& frame : b) last = reassembler.push(frame);
  EXPECT_NE(last, nullptr);
  EXPECT_EQ(reassembler.messages(), 1u);
  EXPECT_EQ(reassembler.dropped(), 1u);
}

TEST(CanSequence, FramesOfTwoMessagesAreNeverSpliced) {
  // GIVEN frames 0-2 of message 7, then (frames 3-5 of 7 and 0-2 of 8 lost) frames 3-5 of 8
  const auto a = encode_can_sequence(test::kVendorPacket, 7, sequence_mapping());
  const auto other = encode_format_a(test::make_frame(1));
  const auto b = encode_can_sequence(other, 8, sequence_mapping());
  CanSequenceReassembler reassembler;
  for (std::size_t i = 0; i < 3; ++i) (void)reassembler.push(a[i]);
  const std::array<std::uint8_t, kFormatASize>* out = nullptr;
  for (std::size_t i = 3; i < 6; ++i) out = reassembler.push(b[i]);
  // THEN the counter mismatch drops it (no spliced message reaches the CRC check)
  EXPECT_EQ(out, nullptr);
  EXPECT_EQ(reassembler.messages(), 0u);
  EXPECT_EQ(reassembler.dropped(), 1u);
}

TEST(CanSequence, MalformedFramesAreCounted) {
  auto frames = encode_can_sequence(test::kVendorPacket, 0, sequence_mapping());
  CanSequenceReassembler reassembler;
  CanFrame short_frame = frames[1];
  short_frame.len = 5;  // frames 0-4 must be 8 bytes
  (void)reassembler.push(frames[0]);
  EXPECT_EQ(reassembler.push(short_frame), nullptr);
  CanFrame bad_index = frames[0];
  bad_index.data[0] = 6;
  EXPECT_EQ(reassembler.push(bad_index), nullptr);
  CanFrame fd = frames[0];
  fd.fd = true;
  EXPECT_EQ(reassembler.push(fd), nullptr);
  EXPECT_EQ(reassembler.malformed(), 3u);
  EXPECT_EQ(reassembler.dropped(), 1u);
  // a last frame padded to 8 bytes is fine
  frames[5].len = 8;
  for (std::size_t i = 0; i < 5; ++i) (void)reassembler.push(frames[i]);
  EXPECT_NE(reassembler.push(frames[5]), nullptr);
}

TEST(CanFd, OneFrameOf48BytesCarriesTheMessageWithZeroPadding) {
  CanMappingConfig config;  // fd, id 0x0A0
  const CanFrame frame = encode_can_fd(test::kVendorPacket, config);
  EXPECT_TRUE(frame.fd);
  EXPECT_EQ(frame.len, 48);
  EXPECT_EQ(frame.id, kCanDefaultFdId);
  for (std::size_t i = 36; i < 48; ++i) EXPECT_EQ(frame.data[i], 0);
  CanFormatADecoder decoder(config);
  const auto* message = decoder.push(frame);
  ASSERT_NE(message, nullptr);
  EXPECT_TRUE(std::equal(message->begin(), message->end(), test::kVendorPacket.begin()));
  // a classic frame, a short FD frame or another identifier is ignored
  CanFrame classic = frame;
  classic.fd = false;
  classic.len = 8;
  EXPECT_EQ(decoder.push(classic), nullptr);
  CanFrame short_fd = frame;
  short_fd.len = 32;
  EXPECT_EQ(decoder.push(short_fd), nullptr);
  CanFrame other = frame;
  other.id = 0x123;
  EXPECT_EQ(decoder.push(other), nullptr);
  CanFrame extended = frame;
  extended.extended = true;
  EXPECT_EQ(decoder.push(extended), nullptr);
  EXPECT_EQ(decoder.messages(), 1u);
  EXPECT_EQ(decoder.ignored(), 4u);
}

}  // namespace
}  // namespace gyrocompass::hal
