#include "gyrocompass/nmea/sentences.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace gyrocompass::nmea {
namespace {

// Fixed-point text of a finite value with `decimals` digits; "" for NaN/Inf.
std::string fixed(double value, int decimals) {
  if (!std::isfinite(value)) return {};
  std::array<char, 48> buf{};
  const int n = std::snprintf(buf.data(), buf.size(), "%.*f", decimals, value);
  if (n <= 0 || static_cast<std::size_t>(n) >= buf.size()) return {};
  std::string text(buf.data(), static_cast<std::size_t>(n));
  if (text.find_first_not_of("-0.") == std::string::npos && text.front() == '-') text.erase(0, 1);
  return text;
}

// "123.45" for a finite heading, rounded to 0.01 deg, then wrapped to [0, 360); "" otherwise.
std::string heading_field(std::optional<double> heading_deg) {
  if (!heading_deg || !std::isfinite(*heading_deg)) return {};
  // Round first, then wrap, so that 359.996 reads 0.00 and never 360.00.
  double h = std::round(*heading_deg * 100.0) / 100.0;
  h = std::fmod(h, 360.0);
  if (h < 0.0) h += 360.0;
  if (h >= 359.995) h = 0.0;
  return fixed(h, 2);
}

}  // namespace

bool valid_talker(std::string_view talker) noexcept {
  return talker.size() == 2 &&
         std::all_of(talker.begin(), talker.end(), [](char c) { return c >= 'A' && c <= 'Z'; });
}

std::uint8_t checksum(std::string_view body) noexcept {
  std::uint8_t sum = 0;
  for (const char c : body) sum = static_cast<std::uint8_t>(sum ^ static_cast<std::uint8_t>(c));
  return sum;
}

std::string sentence(std::string_view body) {
  static constexpr std::string_view kHex = "0123456789ABCDEF";
  const std::uint8_t sum = checksum(body);
  std::string out;
  out.reserve(body.size() + 6);
  out += '$';
  out += body;
  out += '*';
  out += kHex[sum >> 4U];
  out += kHex[sum & 0x0FU];
  out += "\r\n";
  return out;
}

std::string hdt(std::optional<double> heading_deg, std::string_view talker) {
  std::string body(talker);
  body += "HDT,";
  body += heading_field(heading_deg);
  body += ",T";
  return sentence(body);
}

std::string ths(std::optional<double> heading_deg, ThsMode mode, std::string_view talker) {
  const std::string field = heading_field(heading_deg);
  std::string body(talker);
  body += "THS,";
  body += field;
  body += ',';
  body += field.empty() ? static_cast<char>(ThsMode::kNotValid) : static_cast<char>(mode);
  return sentence(body);
}

std::string rot(std::optional<double> rate_deg_min, std::string_view talker) {
  std::string body(talker);
  body += "ROT,";
  if (rate_deg_min && std::isfinite(*rate_deg_min)) {
    // -0.0 would print as "-0.0": rates that round to zero are sent as 0.0.
    const double rounded = std::round(*rate_deg_min * 10.0) / 10.0;
    body += fixed(rounded == 0.0 ? 0.0 : rounded, 1);
    body += ",A";
  } else {
    body += ",V";
  }
  return sentence(body);
}

std::string phtro(std::optional<PitchRoll> attitude) {
  std::string body = "PHTRO,";
  if (attitude && std::isfinite(attitude->pitch_deg) && std::isfinite(attitude->roll_deg)) {
    body += fixed(std::abs(attitude->pitch_deg), 2);
    body += attitude->pitch_deg >= 0.0 ? ",M," : ",P,";
    body += fixed(std::abs(attitude->roll_deg), 2);
    body += attitude->roll_deg >= 0.0 ? ",T" : ",B";
  } else {
    body += ",,,";
  }
  return sentence(body);
}

std::string pgyro(const Status& status) {
  std::string body = "PGYRO,";
  body += status.state;
  body += status.heading_valid ? ",A," : ",V,";
  if (status.heading_std_deg) body += fixed(*status.heading_std_deg, 2);
  body += ',';
  const double progress =
      std::isfinite(status.progress) ? std::clamp(status.progress, 0.0, 1.0) : 0.0;
  body += fixed(std::round(progress * 100.0), 0);  // 0.999 of the window reads 100
  body += ',';
  body += std::to_string(status.motion_restarts);
  return sentence(body);
}

}  // namespace gyrocompass::nmea
