#include "gyrocompass/hal/open_source.hpp"

#include <array>
#include <string>

#include "gyrocompass/common/units.hpp"
#include "gyrocompass/hal/can_source.hpp"
#include "gyrocompass/hal/csv_file_source.hpp"
#include "gyrocompass/hal/file_channel.hpp"
#include "gyrocompass/hal/kvh_stream_source.hpp"
#include "gyrocompass/hal/option_values.hpp"
#include "gyrocompass/hal/playback_speed.hpp"
#include "gyrocompass/hal/recording_format.hpp"
#include "gyrocompass/hal/rotation_format.hpp"
#include "gyrocompass/hal/serial_source.hpp"
#include "gyrocompass/hal/sim/sim_options.hpp"
#include "gyrocompass/hal/sim/sim_source.hpp"
#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::hal {
namespace {

constexpr std::array<std::string_view, 4> kFileOptions{"format", "rate", "rotfmt", "speed"};
constexpr NumberRange kFileRateRange{0.0, common::kMaxImuRate_hz, true, false, "Hz"};

const std::string* find_option(const SourceUri& uri, const char* key) {
  const auto it = uri.options.find(key);
  return it == uri.options.end() ? nullptr : &it->second;
}

std::unique_ptr<ImuSource> open_file_source(const SourceUri& uri) {
  if (uri.path.empty()) throw SourceError("file:// source needs a path, e.g. file:///data/run.kvh");
  check_option_keys("file", uri.options, kFileOptions);

  const auto* format_text = find_option(uri, "format");
  const RecordingFormat format = format_text ? parse_recording_format(*format_text, "format")
                                             : recording_format_for_path(uri.path);
  const auto* rate_text = find_option(uri, "rate");
  const double rate_hz =
      rate_text ? parse_number_option("rate", *rate_text, kFileRateRange) : 1000.0;
  const auto* speed_text = find_option(uri, "speed");
  const PlaybackSpeed speed =
      speed_text ? parse_playback_speed(*speed_text, "speed") : PlaybackSpeed::max();
  const auto* rotfmt_text = find_option(uri, "rotfmt");

  if (format == RecordingFormat::kCsv) {
    // rotfmt=delta: increment columns t_s,dthx..dvz [s, rad, m/s] (simulate --increments).
    const RotationFormat csv_rotation =
        rotfmt_text ? parse_rotation_format(*rotfmt_text, "rotfmt") : RotationFormat::kRate;
    return std::make_unique<CsvFileSource>(uri.path,
                                           CsvSourceOptions{rate_hz, speed, csv_rotation});
  }
  const RotationFormat rotation =
      rotfmt_text ? parse_rotation_format(*rotfmt_text, "rotfmt") : RotationFormat::kDelta;
  return std::make_unique<KvhStreamSource>(std::make_unique<FileChannel>(uri.path),
                                           KvhDecoderConfig{rate_hz, rotation}, speed);
}

}  // namespace

std::unique_ptr<ImuSource> open_source(std::string_view uri) {
  return open_source(parse_source_uri(uri));
}

std::unique_ptr<ImuSource> open_source(const SourceUri& uri) {
  if (uri.scheme == "file") return open_file_source(uri);
  if (uri.scheme == "sim") return sim::make_sim_source(sim::sim_config_from_uri(uri));
  if (uri.scheme == "serial") return open_serial_source(serial_options_from_uri(uri));
  if (uri.scheme == "can") return open_can_source(can_options_from_uri(uri));
  std::string list;
  for (const auto& name : SourceUri::known_schemes()) list += (list.empty() ? "" : ", ") + name;
  throw SourceError("unknown source scheme '" + uri.scheme + "'; known schemes: " + list);
}

}  // namespace gyrocompass::hal
