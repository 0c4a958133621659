// Fuzzes the Format A stream decoder: arbitrary bytes, fed in chunks whose sizes come from the
// input, with rate changes and gap hints. Invariants: every byte of the input is taken, and
// bytes are conserved (each input byte is in exactly one of 36 * frames_ok, bytes_discarded,
// truncated_bytes after finish(): their sum is the input size), time never runs backwards,
// values are converted without UB.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "gyrocompass/hal/kvh_decoder.hpp"

namespace hal = gyrocompass::hal;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  hal::KvhDecoderConfig config;
  config.rotation = (data[0] & 1) != 0 ? hal::RotationFormat::kRate : hal::RotationFormat::kDelta;
  config.rotation_units = (data[0] & 2) != 0 ? hal::RotationUnits::kDeg : hal::RotationUnits::kRad;
  config.temperature_units = static_cast<hal::TemperatureUnits>((data[0] >> 2) & 3);
  config.rate_hz = 1.0 + static_cast<double>(data[1]) * 39.0;  // 1 .. 9946 Hz
  hal::KvhDecoder decoder(config);
  const std::span<const std::uint8_t> bytes(data + 2, size - 2);

  std::int64_t last_t_ns = -1;
  std::size_t offset = 0;
  hal::ImuSample sample;
  while (offset < bytes.size()) {
    const std::size_t chunk = 1 + (bytes[offset] % 97);
    const auto piece = bytes.subspan(offset, std::min(chunk, bytes.size() - offset));
    const std::size_t taken = decoder.feed(piece);
    // The samples are drained after every feed, so the buffer always has room: every byte of the
    // input is taken (and so counted below).
    if (taken == 0 || taken > piece.size()) std::abort();
    offset += taken;
    if (bytes[offset - 1] == 0x5A) decoder.set_rate_hz(900.0 + static_cast<double>(offset % 200));
    if (bytes[offset - 1] == 0xA5) decoder.hint_frames_elapsed(static_cast<double>(offset % 5000));
    while (decoder.next(sample)) {
      if (sample.t_ns < last_t_ns) std::abort();
      last_t_ns = sample.t_ns;
    }
  }
  decoder.finish();
  // Byte accounting against the input itself: 36 * frames + discarded + truncated = input.
  const auto& c = decoder.counters();
  if (c.frames_ok * hal::kFormatASize + c.bytes_discarded + c.truncated_bytes != bytes.size())
    std::abort();
  return 0;
}
