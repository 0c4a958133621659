#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "gyrocompass/hal/byte_channel.hpp"

namespace gyrocompass::hal {

/// ByteChannel over a file (a raw KVH capture). Files never block: the timeout is ignored;
/// end of file is ChannelStatus::kEnd.
class FileChannel final : public ByteChannel {
 public:
  /// Opens `path` read-only. Throws SourceError
  /// "cannot open IMU recording '<path>': <reason>" (missing, unreadable, a directory).
  explicit FileChannel(std::filesystem::path path);
  ~FileChannel() override;

  /// kData with up to buffer.size() bytes, kEnd at end of file, kError on a read failure
  /// (last_error() names the file and the reason). An empty buffer gives kTimeout.
  [[nodiscard]] ChannelRead read_some(std::span<std::uint8_t> buffer,
                                      std::chrono::milliseconds timeout) noexcept override;
  /// "reading '<path>': <reason>" after a kError, empty otherwise.
  [[nodiscard]] std::string last_error() const override { return last_error_; }
  /// "file '<path>'".
  [[nodiscard]] std::string describe() const override;

  /// The file as given to the constructor.
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::string last_error_;
};

}  // namespace gyrocompass::hal
