// Fuzzes the CAN receivers: the input is a list of frames (id, flags, len, payload) pushed
// through CanFormatADecoder for each mapping, and the completed messages through the KVH
// decoder. Invariants: frames are conserved exactly (fd and seq mappings: every frame is ignored,
// a part of a completed message, a part of an abandoned message or a stray, or a part of the
// message still open, and the four counts add up to the frames pushed), checked against a model
// of the receiver written from docs/can.md; each completed message is 36 bytes that the KVH
// decoder takes whole; for the float dialect the counts are bounded; nothing reads out of bounds.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "gyrocompass/hal/can_format_a_decoder.hpp"
#include "gyrocompass/hal/kvh_decoder.hpp"

namespace hal = gyrocompass::hal;

namespace {

/// Frame i of the input: 4 bytes of header (id low, id high, flags, len) + up to 64 data bytes.
bool next_frame(const std::uint8_t*& data, std::size_t& size, hal::CanFrame& frame) {
  if (size < 4) return false;
  frame = {};
  frame.id = static_cast<std::uint32_t>(data[0] | (data[1] << 8)) & 0x7FF;
  frame.fd = (data[2] & 1) != 0;
  frame.extended = (data[2] & 2) != 0;
  if ((data[2] & 4) != 0) frame.id = 0x0A0 + (data[0] % 0x10);  // hit the mapping's ids often
  const std::size_t max = frame.fd ? hal::kCanFdMaxData : hal::kCanClassicMaxData;
  frame.len = static_cast<std::uint8_t>(data[3] % (max + 1));
  data += 4;
  size -= 4;
  const std::size_t n = std::min<std::size_t>(frame.len, size);
  std::memcpy(frame.data.data(), data, n);
  data += n;
  size -= n;
  return true;
}

/// The fd and seq receivers as docs/can.md describes them, frame by frame: where each frame goes.
struct Model {
  hal::CanMappingConfig config;
  std::uint64_t ignored = 0;  ///< other id or kind, malformed
  std::uint64_t in_messages = 0;
  std::uint64_t lost = 0;  ///< parts of abandoned messages and stray frames
  std::uint64_t open = 0;  ///< parts of the message in progress
  std::uint64_t messages = 0;
  std::uint64_t dropped = 0;  ///< abandoned messages
  std::uint8_t next_index = 0;
  std::uint8_t counter = 0;

  void abandon() {
    if (open > 0) {
      ++dropped;
      lost += open;
      open = 0;
    }
  }
  /// True when the frame completes a message.
  bool push(const hal::CanFrame& f) {
    if (f.extended != config.extended || f.id != config.id) {
      ++ignored;
      return false;
    }
    if (config.mapping == hal::CanMapping::kFd) {
      if (!f.fd || f.len < hal::kCanFdFormatALength) {
        ++ignored;
        return false;
      }
      ++messages;
      ++in_messages;
      return true;
    }
    // seq: six classic frames, data[0] = counter << 3 | index, 7 data bytes each (the last >= 1)
    const auto index = static_cast<std::uint8_t>(f.data[0] & 7);
    const auto count = static_cast<std::uint8_t>(f.data[0] >> 3);
    constexpr std::size_t kLast = hal::kCanSequenceFrames - 1;
    const std::size_t last_bytes = hal::kFormatASize - kLast * hal::kCanSequenceBytesPerFrame;
    const bool length_ok = index < kLast ? f.len == 1 + hal::kCanSequenceBytesPerFrame
                                         : f.len >= 1 + last_bytes && f.len <= 8;
    if (f.fd || f.len < 1 || index > kLast || !length_ok) {
      ++ignored;
      abandon();
      return false;
    }
    if (index == 0) {
      abandon();
      counter = count;
    } else if (open == 0 || index != next_index || count != counter) {
      abandon();
      ++lost;  // a stray frame: no message to continue
      return false;
    }
    ++open;
    next_index = static_cast<std::uint8_t>(index + 1);
    if (index < kLast) return false;
    in_messages += open;
    open = 0;
    ++messages;
    return true;
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  hal::CanMappingConfig config;
  config.mapping = static_cast<hal::CanMapping>(data[0] % 3);
  config.id = config.mapping == hal::CanMapping::kSequence ? hal::kCanDefaultSequenceId
                                                           : hal::kCanDefaultFdId;
  config.byte_order = (data[0] & 4) != 0 ? hal::CanByteOrder::kBig : hal::CanByteOrder::kLittle;
  hal::CanFormatADecoder decoder(config);
  hal::KvhDecoderConfig kvh;
  if (config.mapping == hal::CanMapping::kFloat) {
    kvh.rotation = hal::RotationFormat::kRate;
    kvh.temperature_units = hal::TemperatureUnits::kCentiCelsius;
  }
  hal::KvhDecoder kvh_decoder(kvh);
  ++data;
  --size;
  hal::CanFrame frame;
  hal::ImuSample sample;
  Model model;
  model.config = config;
  const bool modelled = config.mapping != hal::CanMapping::kFloat;
  std::uint64_t frames = 0;
  std::uint64_t bytes = 0;
  while (next_frame(data, size, frame)) {
    ++frames;
    const std::uint64_t messages_before = decoder.messages();
    const std::uint64_t ignored_before = decoder.ignored();
    const auto* message = decoder.push(frame);
    // One frame: at most one message, and a message is never also an ignored frame.
    if (decoder.messages() - messages_before != (message != nullptr ? 1U : 0U)) std::abort();
    if (decoder.ignored() - ignored_before > 1) std::abort();
    if (message != nullptr && decoder.ignored() != ignored_before) std::abort();
    if (modelled && model.push(frame) != (message != nullptr)) std::abort();
    if (message != nullptr) {
      // The KVH decoder takes every message whole (its samples are drained each time).
      if (kvh_decoder.feed(*message) != hal::kFormatASize) std::abort();
      bytes += hal::kFormatASize;
      while (kvh_decoder.next(sample)) {
      }
    }
  }
  if (bytes != decoder.messages() * hal::kFormatASize) std::abort();
  if (modelled) {
    // Exact conservation, and the receiver's counters are the model's.
    if (model.ignored + model.in_messages + model.lost + model.open != frames) std::abort();
    if (decoder.messages() != model.messages || decoder.ignored() != model.ignored ||
        decoder.dropped() != model.dropped)
      std::abort();
    const std::uint64_t per_message =
        config.mapping == hal::CanMapping::kFd ? 1 : hal::kCanSequenceFrames;
    if (model.in_messages != per_message * model.messages) std::abort();
  } else {
    // Float: four frames a sample, so completed samples use 4 * messages of the frames.
    if (decoder.ignored() + 4 * decoder.messages() > frames) std::abort();
    if (decoder.dropped() > frames) std::abort();
  }
  return 0;
}
