#include "gyrocompass/hal/recording_writers.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "gyrocompass/hal/source_error.hpp"
#include "text_util.hpp"

namespace gyrocompass::hal {
namespace {

constexpr std::chrono::milliseconds kReadTimeout{200};
constexpr std::size_t kChunkSize = std::size_t{64} * 1024;

/// `<path>.tmp`, renamed to `path` by commit(); removed if never committed.
class TempFile {
 public:
  explicit TempFile(std::filesystem::path path) : path_(std::move(path)), temp_(path_) {
    temp_ += ".tmp";
    file_ = std::fopen(temp_.c_str(), "wbe");
    if (file_ == nullptr) fail(errno);
  }
  ~TempFile() {
    if (file_ != nullptr) std::fclose(file_);
    if (!committed_) {
      std::error_code ignored;
      std::filesystem::remove(temp_, ignored);
    }
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  void write(const void* data, std::size_t size) {
    if (size > 0 && std::fwrite(data, 1, size, file_) != size) fail(errno);
  }
  void commit() {
    std::FILE* file = file_;
    file_ = nullptr;
    if (std::fflush(file) != 0) {
      const int error = errno;
      std::fclose(file);
      fail(error);
    }
    if (std::fclose(file) != 0) fail(errno);
    std::error_code error;
    std::filesystem::rename(temp_, path_, error);
    if (error) {
      throw SourceError("cannot write IMU recording '" + path_.string() + "': " + error.message());
    }
    committed_ = true;
  }

 private:
  [[noreturn]] void fail(int error) const {
    throw SourceError("cannot write IMU recording '" + path_.string() +
                      "': " + detail::errno_text(error));
  }

  std::filesystem::path path_;
  std::filesystem::path temp_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

}  // namespace

std::uint64_t write_kvh_recording(ByteChannel& channel, const std::filesystem::path& path,
                                  std::uint64_t max_bytes) {
  TempFile out(path);
  std::vector<std::uint8_t> buffer(kChunkSize);
  std::uint64_t written = 0;
  while (written < max_bytes) {
    const std::size_t want =
        static_cast<std::size_t>(std::min<std::uint64_t>(buffer.size(), max_bytes - written));
    const ChannelRead got = channel.read_some(std::span(buffer.data(), want), kReadTimeout);
    if (got.status == ChannelStatus::kEnd) break;
    if (got.status == ChannelStatus::kTimeout) continue;
    if (got.status == ChannelStatus::kError) {
      throw SourceError("recording '" + path.string() + "': reading " + channel.describe() +
                        " failed: " + channel.last_error());
    }
    out.write(buffer.data(), got.bytes);
    written += got.bytes;
  }
  out.commit();
  return written;
}

std::uint64_t write_csv_recording(ImuSource& source, const std::filesystem::path& path,
                                  std::uint64_t max_samples) {
  TempFile out(path);
  static constexpr std::string_view kHeader = "t_s,gx,gy,gz,ax,ay,az\n";
  out.write(kHeader.data(), kHeader.size());
  std::array<char, 256> line{};
  std::uint64_t written = 0;
  ImuSample sample;
  while (written < max_samples) {
    const ReadStatus status = source.read(sample, kReadTimeout);
    if (status == ReadStatus::kEndOfStream) break;
    if (status == ReadStatus::kTimeout) continue;
    if (status == ReadStatus::kError) {
      throw SourceError("recording '" + path.string() + "': reading " + source.describe() +
                        " failed: " + source.health().last_error);
    }
    const int length = std::snprintf(
        line.data(), line.size(), "%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e\n",
        static_cast<double>(sample.t_ns) * 1e-9, sample.gyro_rad_s[0], sample.gyro_rad_s[1],
        sample.gyro_rad_s[2], sample.accel_m_s2[0], sample.accel_m_s2[1], sample.accel_m_s2[2]);
    out.write(line.data(), static_cast<std::size_t>(length));
    ++written;
  }
  out.commit();
  return written;
}

}  // namespace gyrocompass::hal
