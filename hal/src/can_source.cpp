#include "gyrocompass/hal/can_source.hpp"

#include <array>
#include <charconv>
#include <string>
#include <vector>

#include "gyrocompass/common/units.hpp"
#include "gyrocompass/hal/kvh_stream_source.hpp"
#include "gyrocompass/hal/option_values.hpp"
#include "gyrocompass/hal/reconnecting_channel.hpp"
#include "gyrocompass/hal/source_error.hpp"
#include "text_util.hpp"

namespace gyrocompass::hal {
namespace {

constexpr std::array<std::string_view, 10> kCanKeys{
    "mapping", "id", "ids", "ext", "endian", "fd", "rate", "rotfmt", "rotunits", "tempunits"};
constexpr NumberRange kRateRange{0.0, common::kMaxImuRate_hz, true, false, "Hz"};

const std::string* find(const SourceUri& uri, const char* key) {
  const auto it = uri.options.find(key);
  return it == uri.options.end() ? nullptr : &it->second;
}

std::uint32_t parse_can_id(std::string_view key, std::string_view text, bool extended) {
  const std::uint32_t max = extended ? kCanExtendedIdMax : kCanStandardIdMax;
  std::string_view digits = text;
  int base = 10;
  if (digits.size() > 2 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) {
    digits.remove_prefix(2);
    base = 16;
  }
  std::uint64_t value = 0;
  const auto [end, error] =
      std::from_chars(digits.data(), digits.data() + digits.size(), value, base);
  if (digits.empty() || error != std::errc() || end != digits.data() + digits.size() ||
      value > max) {
    throw SourceError("invalid value '" + std::string(text) + "' for option '" + std::string(key) +
                      "': expected a CAN identifier (decimal or 0x-hex) in [0, " +
                      (extended ? "0x1FFFFFFF] (ext=1)" : "0x7FF] (11-bit; ext=1 for 29-bit)"));
  }
  return static_cast<std::uint32_t>(value);
}

std::array<std::uint32_t, 4> parse_float_ids(std::string_view text, bool extended) {
  std::vector<std::string_view> parts;
  for (std::string_view rest = text;;) {
    const auto comma = rest.find(',');
    parts.push_back(rest.substr(0, comma));
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  std::array<std::uint32_t, 4> ids{};
  if (parts.size() != ids.size()) {
    throw SourceError("invalid value '" + std::string(text) +
                      "' for option 'ids': expected four comma-separated CAN identifiers (gyro "
                      "XY, gyro Z + status, accel XY, accel Z + temperature)");
  }
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = parse_can_id("ids", parts[i], extended);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    for (std::size_t j = i + 1; j < ids.size(); ++j) {
      if (ids[i] == ids[j]) {
        throw SourceError("invalid value '" + std::string(text) +
                          "' for option 'ids': the four identifiers must differ");
      }
    }
  }
  return ids;
}

}  // namespace

CanSourceOptions can_options_from_uri(const SourceUri& uri) {
  std::vector<std::string_view> allowed(kCanKeys.begin(), kCanKeys.end());
  allowed.insert(allowed.end(), kLiveOptionKeys.begin(), kLiveOptionKeys.end());
  check_option_keys("can", uri.options, allowed);
  if (uri.path.empty() || uri.path.size() > 15 || uri.path.find('/') != std::string::npos) {
    throw SourceError(
        "can:// source needs an interface name of 1 to 15 characters without '/', "
        "e.g. can://can0; got '" +
        uri.path + "'");
  }
  CanSourceOptions out;
  out.channel.interface = uri.path;
  CanMappingConfig& mapping = out.channel.mapping;
  if (const auto* v = find(uri, "mapping")) mapping.mapping = parse_can_mapping(*v, "mapping");
  if (const auto* v = find(uri, "ext")) mapping.extended = parse_flag_option("ext", *v);
  mapping.id = mapping.mapping == CanMapping::kSequence ? kCanDefaultSequenceId : kCanDefaultFdId;

  const bool is_float = mapping.mapping == CanMapping::kFloat;
  if (const auto* v = find(uri, "id")) {
    if (is_float) {
      throw SourceError(
          "option 'id' does not apply to mapping=float; set its four identifiers "
          "with ids=<gyro XY>,<gyro Z>,<accel XY>,<accel Z>");
    }
    mapping.id = parse_can_id("id", *v, mapping.extended);
  }
  if (const auto* v = find(uri, "ids")) {
    if (!is_float) throw SourceError("option 'ids' applies to mapping=float only; use id=");
    mapping.float_ids = parse_float_ids(*v, mapping.extended);
  }
  if (const auto* v = find(uri, "endian")) {
    if (!is_float) throw SourceError("option 'endian' applies to mapping=float only");
    if (detail::iequals(*v, "little")) {
      mapping.byte_order = CanByteOrder::kLittle;
    } else if (detail::iequals(*v, "big")) {
      mapping.byte_order = CanByteOrder::kBig;
    } else {
      throw SourceError("invalid value '" + *v + "' for option 'endian': expected little or big");
    }
  }
  out.channel.fd = mapping.mapping == CanMapping::kFd;
  if (const auto* v = find(uri, "fd")) out.channel.fd = parse_flag_option("fd", *v);
  if (mapping.mapping == CanMapping::kFd && !out.channel.fd) {
    throw SourceError("mapping=fd needs CAN FD frames; remove fd=0 or choose mapping=seq|float");
  }

  if (const auto* v = find(uri, "rate"))
    out.decoder.rate_hz = parse_number_option("rate", *v, kRateRange);
  for (const char* key : {"rotfmt", "rotunits", "tempunits"}) {
    if (is_float && find(uri, key) != nullptr) {
      throw SourceError(std::string("option '") + key +
                        "' does not apply to mapping=float (the dialect carries rad/s and "
                        "0.01 degC)");
    }
  }
  if (is_float) {
    out.decoder.rotation = RotationFormat::kRate;
    out.decoder.temperature_units = TemperatureUnits::kCentiCelsius;
  } else {
    if (const auto* v = find(uri, "rotfmt")) out.decoder.rotation = parse_rotation_format(*v);
    if (const auto* v = find(uri, "rotunits"))
      out.decoder.rotation_units = parse_rotation_units(*v);
    if (const auto* v = find(uri, "tempunits")) {
      out.decoder.temperature_units = parse_temperature_units(*v);
    }
  }
  out.live = parse_live_source_options(uri, out.decoder.rate_hz);
  return out;
}

namespace {

std::unique_ptr<ImuSource> make_source(const CanSourceOptions& options,
                                       std::unique_ptr<ByteChannel> first, ChannelFactory reopen) {
  auto channel = std::make_unique<ReconnectingChannel>(std::move(first), std::move(reopen),
                                                       options.live.reconnect);
  KvhStreamOptions stream = options.live.stream;
  stream.speed = PlaybackSpeed::max();
  return std::make_unique<KvhStreamSource>(std::move(channel), options.decoder, stream);
}

}  // namespace

std::unique_ptr<ImuSource> open_can_source(const CanSourceOptions& options) {
  auto first = std::make_unique<CanChannel>(options.channel);
  ChannelFactory reopen = [channel = options.channel] {
    return std::make_unique<CanChannel>(channel);
  };
  return make_source(options, std::move(first), std::move(reopen));
}

std::unique_ptr<ImuSource> open_can_source(const CanSourceOptions& options, int fd,
                                           std::function<int()> reopen) {
  auto first = std::make_unique<CanChannel>(fd, options.channel);
  ChannelFactory factory = [channel = options.channel, reopen = std::move(reopen)] {
    const int next = reopen ? reopen() : -1;
    if (next < 0) throw SourceError("no CAN descriptor to reopen '" + channel.interface + "'");
    return std::make_unique<CanChannel>(next, channel);
  };
  return make_source(options, std::move(first), std::move(factory));
}

}  // namespace gyrocompass::hal
