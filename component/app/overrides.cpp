#include "overrides.hpp"

#include "gyrocompass/config/config.hpp"
#include "gyrocompass/estimator/alignment/aligner.hpp"

namespace gyrocompass::app {

namespace {
bool given(const CLI::Option* option) { return option != nullptr && option->count() > 0; }

// --method: triad or filter, any case; an error names the value and the allowed set.
CLI::Validator method_validator() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        const auto method = estimator::parse_alignment_method(value);
        if (!method) return "'" + value + "' is not an alignment method; allowed: triad, filter";
        value = estimator::to_string(*method);
        return {};
      },
      "triad|filter", "alignment method");
}
}  // namespace

void ConfigOverrides::add_to(CLI::App& command, Flags flags) {
  source_opt_ = command.add_option("--source", source_,
                                   "IMU source URI: file://PATH[?format=kvh|csv&rate=HZ&speed=max|"
                                   "realtime|FACTOR] or sim://[?heading=DEG&...]");
  if (flags.source_required) {
    source_opt_->required();
  } else {
    source_opt_->description(source_opt_->get_description() +
                             " (default: the config file's source, else sim://)");
  }
  config_file_opt_ = command.add_option("--config", config_file_,
                                        "YAML configuration file (docs/configuration.md)");
  latitude_opt_ = command.add_option("--lat", latitude_deg_,
                                     "geodetic latitude [deg], [-89, 89] (overrides the config)");
  height_opt_ = command.add_option("--height", height_m_,
                                   "height above the WGS84 ellipsoid [m] (overrides the config)");
  window_opt_ = command.add_option("--window", window_s_,
                                   "averaging window for ALIGNED [s] (overrides the config)");
  calibration_opt_ = command.add_option(
      "--calibration", calibration_file_,
      "calibration YAML from `gyrocompass calibrate --out`: its biases are subtracted from every "
      "sample (overrides the config's bias.calibration_file and bias.* values)");
  method_opt_ = command
                    .add_option("--method", method_,
                                "alignment method: filter (default; still or moving base, bias "
                                "states) or triad (the paper's static TRIAD); overrides "
                                "alignment.method")
                    ->transform(method_validator());
  command.add_option("--set", assignments_,
                     "override any config key, e.g. --set alignment.block_s=0.2 (repeatable; "
                     "keys as in docs/configuration.md)");
  if (flags.domain) {
    domain_opt_ = command.add_option("--domain", domain_id_, "DDS domain id, [0, 232]");
  }
  if (flags.sensor_id) {
    sensor_id_opt_ = command.add_option("--sensor-id", sensor_id_,
                                        "key of every published sample (overrides the config)");
  }
}

config::Config ConfigOverrides::build() const {
  const bool from_file = given(config_file_opt_);
  config::Config config = from_file ? config::load_config(config_file_) : config::Config{};
  for (const std::string& assignment : assignments_) config::apply_override(config, assignment);
  if (given(source_opt_)) config.source = source_;
  if (given(latitude_opt_)) config.latitude_deg = latitude_deg_;
  if (given(height_opt_)) config.height_m = height_m_;
  if (given(window_opt_)) config.alignment.window_s = window_s_;
  if (given(domain_opt_)) config.domain_id = domain_id_;
  if (given(sensor_id_opt_)) config.sensor_id = sensor_id_;
  if (given(calibration_opt_)) config.calibration_file = calibration_file_;
  if (given(method_opt_)) {
    config.alignment_method =
        estimator::parse_alignment_method(method_).value_or(config.alignment_method);
  }
  config::validate(config,
                   from_file ? config_file_ + " with command-line overrides" : "command line");
  return config;
}

}  // namespace gyrocompass::app
