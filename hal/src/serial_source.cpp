#include "gyrocompass/hal/serial_source.hpp"

#include <algorithm>
#include <array>
#include <vector>

#include "gyrocompass/common/units.hpp"
#include "gyrocompass/hal/kvh_format_a.hpp"
#include "gyrocompass/hal/kvh_stream_source.hpp"
#include "gyrocompass/hal/option_values.hpp"
#include "gyrocompass/hal/reconnecting_channel.hpp"
#include "gyrocompass/hal/serial_channel.hpp"
#include "gyrocompass/hal/source_error.hpp"
#include "text_util.hpp"

namespace gyrocompass::hal {
namespace {

constexpr std::array<std::string_view, 8> kSerialKeys{"baud",      "rate",  "rotfmt", "rotunits",
                                                      "tempunits", "setup", "bit",    "reply_ms"};
constexpr NumberRange kRateRange{0.0, common::kMaxImuRate_hz, true, false, "Hz"};
constexpr NumberRange kReplyRange{1.0, 60000.0, false, false, "ms"};
constexpr double kBitsPerByte = 10.0;  // 8N1: start + 8 data + stop

const std::string* find(const SourceUri& uri, const char* key) {
  const auto it = uri.options.find(key);
  return it == uri.options.end() ? nullptr : &it->second;
}

bool is_kvh_baud(std::uint64_t baud) noexcept {
  return std::find(kKvhBaudRates.begin(), kKvhBaudRates.end(), baud) != kKvhBaudRates.end();
}

}  // namespace

std::string kvh_baud_rates_text() {
  std::string text;
  for (const auto baud : kKvhBaudRates) text += (text.empty() ? "" : ", ") + std::to_string(baud);
  return text;
}

SerialSourceOptions serial_options_from_uri(const SourceUri& uri) {
  if (uri.path.empty()) {
    throw SourceError("serial:// source needs a device path, e.g. serial:///dev/ttyUSB0");
  }
  std::vector<std::string_view> allowed(kSerialKeys.begin(), kSerialKeys.end());
  allowed.insert(allowed.end(), kLiveOptionKeys.begin(), kLiveOptionKeys.end());
  check_option_keys("serial", uri.options, allowed);

  SerialSourceOptions out;
  out.path = uri.path;
  if (const auto* baud = find(uri, "baud")) {
    const std::uint64_t value = parse_unsigned_option("baud", *baud);
    if (!is_kvh_baud(value)) {
      throw SourceError("invalid value '" + *baud +
                        "' for option 'baud': expected one of the KVH 1750 rates " +
                        kvh_baud_rates_text());
    }
    out.baud = static_cast<std::uint32_t>(value);
  }
  if (const auto* rate = find(uri, "rate")) {
    out.decoder.rate_hz = parse_number_option("rate", *rate, kRateRange);
  }
  if (const auto* v = find(uri, "rotfmt"))
    out.decoder.rotation = parse_rotation_format(*v, "rotfmt");
  if (const auto* v = find(uri, "rotunits")) {
    out.decoder.rotation_units = parse_rotation_units(*v, "rotunits");
  }
  if (const auto* v = find(uri, "tempunits")) {
    out.decoder.temperature_units = parse_temperature_units(*v, "tempunits");
  }
  if (const auto* v = find(uri, "setup")) out.setup = parse_flag_option("setup", *v);
  if (const auto* v = find(uri, "bit")) out.query_bit = parse_flag_option("bit", *v);
  if (const auto* v = find(uri, "reply_ms")) {
    const double ms = parse_number_option("reply_ms", *v, kReplyRange);
    out.reply_timeout = std::chrono::milliseconds(static_cast<std::int64_t>(ms));
  }

  const double needed_baud = static_cast<double>(kFormatASize) * kBitsPerByte * out.decoder.rate_hz;
  if (needed_baud > static_cast<double>(out.baud)) {
    throw SourceError("baud " + std::to_string(out.baud) + " cannot carry Format A at " +
                      detail::format_number(out.decoder.rate_hz) + " Hz (36 bytes x 10 bits x " +
                      detail::format_number(out.decoder.rate_hz) +
                      " Hz = " + detail::format_number(needed_baud) +
                      " baud); choose a higher baud or a lower rate");
  }
  if (out.setup && !is_kvh_data_rate(out.decoder.rate_hz)) {
    throw SourceError("invalid value '" + detail::format_number(out.decoder.rate_hz) +
                      "' for option 'rate' with setup=1: =DR accepts " + kvh_data_rates_text() +
                      " Hz");
  }
  out.live = parse_live_source_options(uri, out.decoder.rate_hz);
  return out;
}

std::unique_ptr<ImuSource> open_serial_source(const SerialSourceOptions& options) {
  // SerialPort opens any termios rate; the device has its own list (reopens use the same baud).
  if (!is_kvh_baud(options.baud)) {
    throw SourceError("baud rate " + std::to_string(options.baud) + " for serial port '" +
                      options.path +
                      "' is not one the KVH 1750 supports; allowed: " + kvh_baud_rates_text());
  }
  KvhSetupRequest setup;
  setup.configure = options.setup;
  setup.rate_hz = options.decoder.rate_hz;
  setup.rotation = options.decoder.rotation;
  setup.rotation_units = options.decoder.rotation_units;
  setup.temperature_units = options.decoder.temperature_units;
  setup.query_bit = options.query_bit;
  setup.reply_timeout = options.reply_timeout;
  auto first = std::make_unique<SerialChannel>(options.path, options.baud, setup);
  ChannelFactory reopen = [path = options.path, baud = options.baud] {
    return std::make_unique<SerialChannel>(path, baud);
  };
  auto channel = std::make_unique<ReconnectingChannel>(std::move(first), std::move(reopen),
                                                       options.live.reconnect);
  KvhStreamOptions stream = options.live.stream;
  stream.speed = PlaybackSpeed::max();
  return std::make_unique<KvhStreamSource>(std::move(channel), options.decoder, stream);
}

}  // namespace gyrocompass::hal
