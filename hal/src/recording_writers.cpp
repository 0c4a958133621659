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

#include "gyrocompass/common/atomic_file.hpp"
#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::hal {
namespace {

constexpr std::chrono::milliseconds kReadTimeout{200};
constexpr std::size_t kChunkSize = std::size_t{64} * 1024;

/// An AtomicFile (temporary file, fsync, rename) whose errors are SourceErrors naming the
/// recording; removed if never committed, so `path` is the old file or the whole new one.
class TempFile {
 public:
  explicit TempFile(const std::filesystem::path& path) try : path_(path), file_(path) {
  } catch (const common::AtomicFileError& e) {
    throw SourceError("cannot write IMU recording '" + path.string() + "': " + e.code().message());
  }

  void write(const void* data, std::size_t size) {
    try {
      file_.write(data, size);
    } catch (const common::AtomicFileError& e) {
      fail(e);
    }
  }
  void commit() {
    try {
      file_.commit();
    } catch (const common::AtomicFileError& e) {
      fail(e);
    }
  }

 private:
  [[noreturn]] void fail(const common::AtomicFileError& e) const {
    throw SourceError("cannot write IMU recording '" + path_.string() + "': " + e.code().message());
  }

  std::filesystem::path path_;
  common::AtomicFile file_;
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
