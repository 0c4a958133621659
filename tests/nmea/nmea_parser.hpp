#pragma once

// An NMEA 0183 parser for the tests, written from the standard and independent of
// gyrocompass::nmea: it checks framing and the checksum itself and splits the fields.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gyrocompass::nmea::test {

struct Parsed {
  std::string address;              ///< "HEHDT", "PHTRO", "PGYRO"
  std::vector<std::string> fields;  ///< after the address, split at ','
};

inline int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;  // NMEA checksums are upper-case hex
}

/// nullopt unless `line` is "$<printable body>*HH" (optionally "\r\n") with the right checksum.
inline std::optional<Parsed> parse(std::string_view line) {
  if (line.size() >= 2 && line.substr(line.size() - 2) == "\r\n") line.remove_suffix(2);
  if (line.size() < 4 || line.front() != '$' || line[line.size() - 3] != '*') return std::nullopt;
  if (line.size() + 2 > 82) return std::nullopt;
  const std::string_view body = line.substr(1, line.size() - 4);
  unsigned sum = 0;
  for (const char c : body) {
    if (c < 0x20 || c > 0x7e || c == '$' || c == '*' || c == '!') return std::nullopt;
    sum ^= static_cast<unsigned char>(c);
  }
  const int hi = hex_value(line[line.size() - 2]);
  const int lo = hex_value(line[line.size() - 1]);
  if (hi < 0 || lo < 0 || static_cast<unsigned>(hi * 16 + lo) != sum) return std::nullopt;
  Parsed p;
  std::size_t start = 0;
  bool first = true;
  while (true) {
    const std::size_t comma = body.find(',', start);
    const std::string_view part = body.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    if (first) {
      p.address = std::string(part);
      first = false;
    } else {
      p.fields.emplace_back(part);
    }
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return p;
}

}  // namespace gyrocompass::nmea::test
