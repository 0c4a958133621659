#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

#include "gyrocompass/hal/imu_source.hpp"
#include "gyrocompass/hal/pacer.hpp"
#include "gyrocompass/hal/playback_speed.hpp"
#include "gyrocompass/hal/rotation_format.hpp"

namespace gyrocompass::hal {

/// Settings of a CSV playback.
struct CsvSourceOptions {
  double nominal_rate_hz = 1000.0;             ///< reported by nominal_rate_hz() [Hz], (0, 10000]
  PlaybackSpeed speed = PlaybackSpeed::max();  ///< pacing by the t_s column; default max
  /// kRate: columns are rates [rad/s, m/s^2]. kDelta: increments [rad, m/s] over the interval
  /// ending at t_s, divided by the time since the previous line (the first line by
  /// 1 / nominal_rate_hz).
  RotationFormat rotation = RotationFormat::kRate;
};

/// Plays back a text recording with columns `t_s,gx,gy,gz,ax,ay,az`
/// (time [s], angular rate [rad/s], specific force [m/s^2], body axes).
/// - an optional header line (first non-comment line starting with a letter) is skipped, as are
///   lines starting with '#' and blank lines; CR LF line ends are accepted;
/// - t_ns = round((t_s - t_s of the first sample) * 1e9); t_s and t_ns must increase strictly
///   (a line less than 1 ns after the previous one, or more than 2^62 ns from the first, is a
///   bad line), and with kDelta every increment over its interval must be a finite rate;
/// - status is all valid, sequence counts 0..127, temperature_c is NaN (not recorded);
/// - a bad line is skipped: parse_errors++, last_error = "line N: <what is wrong>".
/// read() is called from one thread; health() may be called from another.
class CsvFileSource final : public ImuSource {
 public:
  /// Opens `path`. Throws SourceError "cannot open IMU recording '<path>': <reason>", or for
  /// options out of range.
  explicit CsvFileSource(std::filesystem::path path, CsvSourceOptions options = {});

  /// kSample, kTimeout (paced sample not due before the timeout), kEndOfStream (end of file)
  /// or kError (read failure: io_errors++, last_error set). Bad lines are skipped, not returned.
  [[nodiscard]] ReadStatus read(ImuSample& sample,
                                std::chrono::milliseconds timeout) noexcept override;
  /// frames_ok (samples delivered), parse_errors, io_errors, last_error.
  [[nodiscard]] SourceHealth health() const override;
  /// "csv file '<path>' @ 1000 Hz, speed max".
  [[nodiscard]] std::string describe() const override;
  /// The configured nominal rate [Hz] (the file's own time column drives t_ns).
  [[nodiscard]] double nominal_rate_hz() const noexcept override {
    return options_.nominal_rate_hz;
  }

 private:
  struct FileCloser {
    void operator()(std::FILE* file) const noexcept { std::fclose(file); }
  };
  struct LineBufferFree {
    void operator()(char* buffer) const noexcept;
  };

  /// Reads lines until one parses into pending_; false with `status` set at end/error.
  bool fill_pending(ReadStatus& status) noexcept;
  /// Splits one content line into t_s,gx,gy,gz,ax,ay,az; on failure returns false and sets
  /// `error`.
  static bool parse_line(std::string_view line, std::array<double, 7>& values, std::string& error);

  std::filesystem::path path_;
  CsvSourceOptions options_;
  std::unique_ptr<std::FILE, FileCloser> file_;
  std::unique_ptr<char, LineBufferFree> line_buffer_;
  std::size_t line_capacity_ = 0;
  std::uint64_t line_number_ = 0;
  bool seen_content_ = false;  // a header is only accepted before any other content line
  bool have_first_time_ = false;
  double first_t_s_ = 0.0;
  double last_t_s_ = 0.0;
  std::int64_t last_t_ns_ = 0;
  std::uint64_t samples_ = 0;
  Pacer pacer_;
  ImuSample pending_{};
  bool have_pending_ = false;
  bool ended_ = false;
  mutable std::mutex mutex_;  // guards health_
  SourceHealth health_;
};

}  // namespace gyrocompass::hal
