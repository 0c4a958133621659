#include "gyrocompass/hal/csv_file_source.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <utility>

#include "gyrocompass/common/units.hpp"
#include "gyrocompass/hal/source_error.hpp"
#include "text_util.hpp"

namespace gyrocompass::hal {
namespace {

constexpr std::size_t kColumns = 7;  // t_s, gx, gy, gz, ax, ay, az
constexpr std::string_view kColumnNames = "t_s,gx,gy,gz,ax,ay,az";
constexpr double kNanosecondsPerSecond = 1e9;
constexpr int kSequenceModulus = 128;
// |t_ns| bound: 2^62 ns (146 years), far inside int64 and exactly representable.
constexpr double kMaxTimeNs = 4611686018427387904.0;

bool is_letter(char c) noexcept { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

}  // namespace

void CsvFileSource::LineBufferFree::operator()(char* buffer) const noexcept { std::free(buffer); }

CsvFileSource::CsvFileSource(std::filesystem::path path, CsvSourceOptions options)
    : path_(std::move(path)), options_(options), pacer_(options.speed) {
  if (!(options_.nominal_rate_hz > 0.0 && options_.nominal_rate_hz <= common::kMaxImuRate_hz)) {
    throw SourceError("CsvFileSource: nominal rate " +
                      detail::format_number(options_.nominal_rate_hz) +
                      " Hz outside (0, 10000] Hz");
  }
  file_.reset(std::fopen(path_.c_str(), "re"));
  int error = errno;
  struct stat info {};
  if (file_ && ::fstat(::fileno(file_.get()), &info) == 0 && S_ISDIR(info.st_mode)) {
    file_.reset();
    error = EISDIR;
  }
  if (!file_) {
    throw SourceError("cannot open IMU recording '" + path_.string() +
                      "': " + detail::errno_text(error));
  }
}

bool CsvFileSource::parse_line(std::string_view line, std::array<double, 7>& values,
                               std::string& error) {
  std::size_t count = 0;
  std::string_view rest = line;
  while (true) {
    const auto comma = rest.find(',');
    const std::string_view field = detail::trim(rest.substr(0, comma));
    if (count < kColumns) {
      const auto value = detail::parse_double(field);
      if (!value) {
        error = "field " + std::to_string(count + 1) + " '" + std::string(field) +
                "' is not a finite number";
        return false;
      }
      values[count] = *value;
    }
    ++count;
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (count != kColumns) {
    error = "expected " + std::to_string(kColumns) + " comma-separated numbers (" +
            std::string(kColumnNames) + "), got " + std::to_string(count) + " fields";
    return false;
  }
  return true;
}

bool CsvFileSource::fill_pending(ReadStatus& status) noexcept {
  try {
    for (;;) {
      char* raw = line_buffer_.release();
      errno = 0;
      const ssize_t length = ::getline(&raw, &line_capacity_, file_.get());
      line_buffer_.reset(raw);
      if (length < 0) {
        if (std::ferror(file_.get()) != 0) {
          const int error = errno;
          std::clearerr(file_.get());
          const std::lock_guard lock(mutex_);
          ++health_.io_errors;
          health_.last_error = "reading '" + path_.string() + "': " + detail::errno_text(error);
          status = ReadStatus::kError;
          return false;
        }
        ended_ = true;
        status = ReadStatus::kEndOfStream;
        return false;
      }
      ++line_number_;
      const std::string_view line =
          detail::trim(std::string_view(raw, static_cast<std::size_t>(length)));
      if (line.empty() || line.front() == '#') continue;
      const bool first_content = !seen_content_;
      seen_content_ = true;
      if (first_content && is_letter(line.front())) continue;  // header line
      std::array<double, kColumns> values{};
      std::string error;
      if (parse_line(line, values, error) && have_first_time_ && !(values[0] > last_t_s_)) {
        error = "time " + detail::format_number(values[0]) +
                " s is not after the previous sample's " + detail::format_number(last_t_s_) + " s";
      }
      // t_ns must be representable and strictly increasing too: two times closer than 0.5 ns
      // round to the same t_ns, a time ~292 years after the first does not fit in int64.
      const double t_ns = have_first_time_ ? (values[0] - first_t_s_) * kNanosecondsPerSecond : 0.0;
      std::int64_t rounded_t_ns = 0;
      if (error.empty()) {
        if (!(std::abs(t_ns) < kMaxTimeNs)) {
          error = "time " + detail::format_number(values[0]) +
                  " s is too far from the first sample's " + detail::format_number(first_t_s_) +
                  " s";
        } else {
          rounded_t_ns = std::llround(t_ns);
          if (have_first_time_ && rounded_t_ns <= last_t_ns_) {
            error = "time " + detail::format_number(values[0]) +
                    " s is less than 1 ns after the previous sample's " +
                    detail::format_number(last_t_s_) + " s";
          }
        }
      }
      // Increments become rates over the interval since the previous line.
      const double scale =
          options_.rotation == RotationFormat::kDelta
              ? 1.0 / (have_first_time_ ? values[0] - last_t_s_ : 1.0 / options_.nominal_rate_hz)
              : 1.0;
      if (error.empty()) {
        for (std::size_t column = 1; column < kColumns; ++column) {
          if (!std::isfinite(values[column] * scale)) {
            error = "field " + std::to_string(column + 1) + " '" +
                    detail::format_number(values[column]) + "' over " +
                    detail::format_number(1.0 / scale) + " s is not a finite rate";
            break;
          }
        }
      }
      if (!error.empty()) {
        const std::lock_guard lock(mutex_);
        ++health_.parse_errors;
        health_.last_error = "line " + std::to_string(line_number_) + ": " + error;
        continue;
      }
      if (!have_first_time_) {
        have_first_time_ = true;
        first_t_s_ = values[0];
      }
      last_t_s_ = values[0];
      last_t_ns_ = rounded_t_ns;
      pending_.t_ns = rounded_t_ns;
      for (std::size_t axis = 0; axis < 3; ++axis) {
        pending_.gyro_rad_s[axis] = values[1 + axis] * scale;
        pending_.accel_m_s2[axis] = values[4 + axis] * scale;
      }
      pending_.temperature_c = std::numeric_limits<double>::quiet_NaN();
      pending_.status = kStatusAllValid;
      pending_.sequence = static_cast<std::uint8_t>(samples_ % kSequenceModulus);
      ++samples_;
      {
        const std::lock_guard lock(mutex_);
        ++health_.frames_ok;
      }
      return true;
    }
  } catch (...) {  // out of memory while composing a message
    status = ReadStatus::kError;
    return false;
  }
}

ReadStatus CsvFileSource::read(ImuSample& sample, std::chrono::milliseconds timeout) noexcept {
  const auto deadline = Pacer::deadline_after(timeout);
  if (!have_pending_) {
    if (ended_) return ReadStatus::kEndOfStream;
    ReadStatus status = ReadStatus::kTimeout;
    if (!fill_pending(status)) return status;
    have_pending_ = true;
  }
  if (!pacer_.wait(pending_.t_ns, deadline)) return ReadStatus::kTimeout;
  sample = pending_;
  have_pending_ = false;
  return ReadStatus::kSample;
}

SourceHealth CsvFileSource::health() const {
  const std::lock_guard lock(mutex_);
  return health_;
}

std::string CsvFileSource::describe() const {
  return "csv file '" + path_.string() + "' @ " + detail::format_number(options_.nominal_rate_hz) +
         " Hz, speed " + to_string(options_.speed);
}

}  // namespace gyrocompass::hal
