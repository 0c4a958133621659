#include "gyrocompass/hal/kvh_device_setup.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <string_view>

#include "gyrocompass/hal/kvh_format_a.hpp"
#include "gyrocompass/hal/source_error.hpp"
#include "text_util.hpp"

namespace gyrocompass::hal {
namespace {

using Clock = std::chrono::steady_clock;
// An unterminated "line" (binary output before config mode) is cut to its tail: enough for an
// echo to be recognised when its terminator arrives.
constexpr std::size_t kMaxPartialLine = 1024;
constexpr std::size_t kKeptTail = 64;
constexpr std::size_t kMaxShownReply = 60;
constexpr std::size_t kReadChunk = 512;
constexpr std::string_view kInvalid = "INVALID";

bool ends_with_nocase(std::string_view text, std::string_view suffix) noexcept {
  return text.size() >= suffix.size() &&
         detail::iequals(text.substr(text.size() - suffix.size()), suffix);
}

bool contains_nocase(std::string_view text, std::string_view needle) noexcept {
  if (needle.size() > text.size()) return false;
  for (std::size_t i = 0; i + needle.size() <= text.size(); ++i) {
    if (detail::iequals(text.substr(i, needle.size()), needle)) return true;
  }
  return false;
}

/// Printable form of a reply for a message.
std::string shown(std::string_view reply) {
  std::string out;
  for (const char c : reply.substr(0, kMaxShownReply)) {
    out += (c >= 0x20 && c < 0x7F) ? c : '?';
  }
  if (reply.size() > kMaxShownReply) out += "...";
  return out;
}

/// Reads the port for the command exchange and remembers what it read.
class Exchange {
 public:
  Exchange(SerialPort& port, const KvhSetupRequest& request) : port_(port), request_(request) {}

  void send(std::string_view command) {
    std::string line(command);
    line += "\r\n";
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(line.data());
    if (!port_.write_all(std::span(bytes, line.size()), request_.reply_timeout)) {
      throw SourceError("cannot send '" + std::string(command) +
                        "' to the KVH device: " + port_.last_error());
    }
  }

  /// Reads more bytes into bytes_ until `deadline`; false on timeout.
  bool read_more(Clock::time_point deadline, std::string_view during) {
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) return false;
    std::array<std::uint8_t, kReadChunk> chunk{};
    const ChannelRead got = port_.read_some(chunk, left);
    if (got.status == ChannelStatus::kError) {
      throw SourceError(port_.last_error() + " during '" + std::string(during) + "'");
    }
    if (got.status == ChannelStatus::kData)
      bytes_.insert(bytes_.end(), chunk.begin(), chunk.begin() + got.bytes);
    return true;
  }

  /// Sends `command` and waits for its echo (the command without its '=' prefix).
  void command(std::string_view command) {
    send(command);
    const std::string_view echo = command.substr(1);
    const auto deadline = Clock::now() + request_.reply_timeout;
    for (;;) {
      // Complete lines, split at CR or LF.
      std::size_t start = 0;
      for (std::size_t i = 0; i < bytes_.size(); ++i) {
        if (bytes_[i] != '\r' && bytes_[i] != '\n') continue;
        const std::string_view line(reinterpret_cast<const char*>(bytes_.data()) + start,
                                    i - start);
        start = i + 1;
        if (contains_nocase(line, std::string(kInvalid) + ",")) {
          throw SourceError("the KVH device on " + port_.describe() + " rejected '" +
                            std::string(command) + "': it replied '" + shown(detail::trim(line)) +
                            "'");
        }
        if (ends_with_nocase(line, echo)) {
          bytes_.erase(bytes_.begin(), bytes_.begin() + static_cast<std::ptrdiff_t>(start));
          return;
        }
      }
      bytes_.erase(bytes_.begin(), bytes_.begin() + static_cast<std::ptrdiff_t>(start));
      if (bytes_.size() > kMaxPartialLine) {
        bytes_.erase(bytes_.begin(), bytes_.end() - static_cast<std::ptrdiff_t>(kKeptTail));
      }
      if (!read_more(deadline, command)) {
        throw SourceError("no reply to '" + std::string(command) + "' from " + port_.describe() +
                          " within " + std::to_string(request_.reply_timeout.count()) +
                          " ms (expected '" + std::string(echo) +
                          "'; is a KVH 1750 connected, at this baud rate?)");
      }
    }
  }

  KvhBitReport query_bit() {
    bytes_.clear();
    send("?BIT");
    const auto deadline = Clock::now() + request_.reply_timeout;
    for (;;) {
      auto it = std::search(bytes_.begin(), bytes_.end(), kBitHeader.begin(), kBitHeader.end());
      while (it != bytes_.end() &&
             bytes_.end() - it >= static_cast<std::ptrdiff_t>(kBitMessageSize)) {
        const auto report =
            parse_kvh_bit(std::span<const std::uint8_t, kBitMessageSize>(&*it, kBitMessageSize));
        if (report) {
          bytes_.clear();
          return *report;
        }
        bad_bit_ = true;
        it = std::search(it + 1, bytes_.end(), kBitHeader.begin(), kBitHeader.end());
      }
      if (!read_more(deadline, "?BIT")) {
        throw SourceError(
            std::string(bad_bit_ ? "only BIT replies with a bad checksum" : "no BIT reply") +
            " to '?BIT' from " + port_.describe() + " within " +
            std::to_string(request_.reply_timeout.count()) +
            " ms (expected FE 81 00 AA + 6 status bytes + checksum)");
      }
    }
  }

  /// Drops `count` Format A messages of the resumed stream; returns the bytes after them.
  std::vector<std::uint8_t> discard_frames(int count, int& discarded) {
    bytes_.clear();
    const auto deadline = Clock::now() + request_.reply_timeout;
    discarded = 0;
    while (discarded < count) {
      auto it =
          std::search(bytes_.begin(), bytes_.end(), kFormatAHeader.begin(), kFormatAHeader.end());
      while (it != bytes_.end() && bytes_.end() - it >= static_cast<std::ptrdiff_t>(kFormatASize)) {
        if (parse_format_a(std::span<const std::uint8_t, kFormatASize>(&*it, kFormatASize))) {
          bytes_.erase(bytes_.begin(), it + static_cast<std::ptrdiff_t>(kFormatASize));
          ++discarded;
          break;
        }
        it = std::search(it + 1, bytes_.end(), kFormatAHeader.begin(), kFormatAHeader.end());
      }
      if (discarded == count) break;
      if (it == bytes_.end() && bytes_.size() > kKeptTail) {
        bytes_.erase(bytes_.begin(), bytes_.end() - static_cast<std::ptrdiff_t>(kFormatASize));
      }
      if (!read_more(deadline, "=CONFIG,0")) {
        throw SourceError("no Format A output from " + port_.describe() + " within " +
                          std::to_string(request_.reply_timeout.count()) +
                          " ms after '=CONFIG,0' (the device did not resume streaming)");
      }
    }
    return std::move(bytes_);
  }

 private:
  SerialPort& port_;
  const KvhSetupRequest& request_;
  std::vector<std::uint8_t> bytes_;
  bool bad_bit_ = false;
};

std::string upper(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(), [](char c) {
    return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c;
  });
  return out;
}

}  // namespace

std::string kvh_data_rates_text() {
  std::string text;
  for (const int rate : kKvhDataRates_hz) text += (text.empty() ? "" : ", ") + std::to_string(rate);
  return text;
}

bool is_kvh_data_rate(double rate_hz) noexcept {
  return std::any_of(kKvhDataRates_hz.begin(), kKvhDataRates_hz.end(),
                     [rate_hz](int rate) { return static_cast<double>(rate) == rate_hz; });
}

KvhSetupResult run_kvh_setup(SerialPort& port, const KvhSetupRequest& request) {
  KvhSetupResult result;
  if (!request.configure && !request.query_bit) return result;
  if (request.reply_timeout.count() <= 0) {
    throw SourceError("KVH setup: reply timeout " + std::to_string(request.reply_timeout.count()) +
                      " ms must be > 0");
  }
  if (request.configure && !is_kvh_data_rate(request.rate_hz)) {
    throw SourceError("data rate " + detail::format_number(request.rate_hz) +
                      " Hz cannot be set on a KVH 1750 (=DR); allowed: " + kvh_data_rates_text() +
                      " Hz");
  }
  port.flush_input();
  Exchange exchange(port, request);
  exchange.command("=CONFIG,1");
  if (request.configure) {
    exchange.command("=DR," + std::to_string(static_cast<int>(request.rate_hz)));
    exchange.command("=ROTFMT," + upper(to_string(request.rotation)));
    exchange.command("=ROTUNITS," + upper(to_string(request.rotation_units)));
    exchange.command("=TEMPUNITS," + std::string(to_string(request.temperature_units)));
  }
  if (request.query_bit) result.bit = exchange.query_bit();
  exchange.send("=CONFIG,0");
  if (request.configure && request.discard_frames > 0) {
    result.leftover = exchange.discard_frames(request.discard_frames, result.frames_discarded);
  }
  return result;
}

}  // namespace gyrocompass::hal
