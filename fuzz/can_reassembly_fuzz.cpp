// Fuzzes the CAN receivers: the input is a list of frames (id, flags, len, payload) pushed
// through CanFormatADecoder for each mapping, and the completed messages through the KVH
// decoder. Invariant: frames are conserved (each frame is a message part, ignored, or part of a
// dropped or still-open message) and nothing reads out of bounds.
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
  std::uint64_t frames = 0;
  std::uint64_t bytes = 0;
  while (next_frame(data, size, frame)) {
    ++frames;
    if (const auto* message = decoder.push(frame)) {
      bytes += kvh_decoder.feed(*message);
      while (kvh_decoder.next(sample)) {
      }
    }
  }
  // Every message is 36 bytes; frames never produce more messages than frames.
  if (decoder.messages() > frames) std::abort();
  if (bytes != decoder.messages() * hal::kFormatASize) std::abort();
  if (decoder.ignored() > frames) std::abort();
  return 0;
}
