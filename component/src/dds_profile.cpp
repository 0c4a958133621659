#include "gyrocompass/component/dds_profile.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace gyrocompass::component {

std::string tether_profile_fragment() {
  const std::string_view xml = tether_profile_xml();
  std::string out;
  out.reserve(xml.size());
  std::size_t i = 0;
  while (i < xml.size()) {
    if (xml.compare(i, 4, "<!--") == 0) {
      const std::size_t end = xml.find("-->", i + 4);
      i = end == std::string_view::npos ? xml.size() : end + 3;
      continue;
    }
    if (xml.compare(i, 5, "<?xml") == 0) {
      const std::size_t end = xml.find("?>", i);
      i = end == std::string_view::npos ? xml.size() : end + 2;
      continue;
    }
    out += xml[i];
    ++i;
  }
  // Drop the whitespace between tags (indentation, newlines); text values have none.
  std::string compact;
  compact.reserve(out.size());
  bool after_tag = true;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const char c = out[k];
    const bool space = c == ' ' || c == '\n' || c == '\r' || c == '\t';
    if (space && after_tag) {
      const std::size_t next = out.find_first_not_of(" \n\r\t", k);
      if (next == std::string::npos || out[next] == '<') {
        k = (next == std::string::npos ? out.size() : next) - 1;
        continue;
      }
    }
    compact += c;
    after_tag = c == '>';
  }
  return compact;
}

namespace {

config::DdsProfile profile_named(std::string_view profile) {
  if (const auto known = config::parse_dds_profile(profile)) return *known;
  throw std::invalid_argument("DDS profile \"" + std::string(profile) +
                              "\" unknown, allowed: default, tether");
}

}  // namespace

std::string cyclonedds_uri_for(config::DdsProfile profile, std::string_view current) {
  if (profile != config::DdsProfile::kTether) return std::string(current);
  std::string uri = tether_profile_fragment();
  if (!current.empty()) {
    uri += ',';
    uri += current;
  }
  return uri;
}

std::string cyclonedds_uri_for(std::string_view profile, std::string_view current) {
  return cyclonedds_uri_for(profile_named(profile), current);
}

void select_dds_profile(config::DdsProfile profile) {
  if (profile == config::DdsProfile::kDefault) return;
  const char* current = std::getenv("CYCLONEDDS_URI");
  const std::string uri = cyclonedds_uri_for(profile, current == nullptr ? "" : current);
  if (::setenv("CYCLONEDDS_URI", uri.c_str(), 1) != 0) {
    throw std::runtime_error(std::string("setting CYCLONEDDS_URI for the ") +
                             std::string(config::to_string(profile)) +
                             " profile: " + std::strerror(errno));
  }
}

void select_dds_profile(std::string_view profile) { select_dds_profile(profile_named(profile)); }

std::string run_sizing_fragment() {
  return "<CycloneDDS><Domain Id=\"any\"><Internal><MaxSampleSize>" +
         std::to_string(kMaxSampleKiB) +
         "KiB</MaxSampleSize></Internal><Sizing><ReceiveBufferSize>" +
         std::to_string(kReceiveBufferKiB) +
         "KiB</ReceiveBufferSize></Sizing></Domain></CycloneDDS>";
}

std::string with_run_sizing(std::string_view current) {
  std::string uri = run_sizing_fragment();
  if (!current.empty()) {
    uri += ',';
    uri += current;
  }
  return uri;
}

void select_run_sizing() {
  const char* current = std::getenv("CYCLONEDDS_URI");
  const std::string uri = with_run_sizing(current == nullptr ? "" : current);
  if (::setenv("CYCLONEDDS_URI", uri.c_str(), 1) != 0) {
    throw std::runtime_error(std::string("setting CYCLONEDDS_URI (run sizing): ") +
                             std::strerror(errno));
  }
}

bool apply_tether_rates(config::Config& config) noexcept {
  if (config.dds_profile != config::DdsProfile::kTether) return false;
  const config::Config defaults;
  bool changed = false;
  if (config.attitude_rate_hz == defaults.attitude_rate_hz) {
    config.attitude_rate_hz = kTetherAttitudeRateHz;
    changed = true;
  }
  if (config.health_rate_hz == defaults.health_rate_hz) {
    config.health_rate_hz = kTetherHealthRateHz;
    changed = true;
  }
  if (config.navigation_rate_hz == defaults.navigation_rate_hz) {
    config.navigation_rate_hz = kTetherNavigationRateHz;
    changed = true;
  }
  return changed;
}

}  // namespace gyrocompass::component
