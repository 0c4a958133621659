#include "gyrocompass/hal/file_channel.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <utility>

#include "gyrocompass/hal/source_error.hpp"
#include "text_util.hpp"

namespace gyrocompass::hal {

FileChannel::FileChannel(std::filesystem::path path) : path_(std::move(path)) {
  const auto fail = [this](int error) {
    throw SourceError("cannot open IMU recording '" + path_.string() +
                      "': " + detail::errno_text(error));
  };
  fd_ = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) fail(errno);
  struct stat info {};
  if (::fstat(fd_, &info) != 0 || S_ISDIR(info.st_mode)) {
    const int error = S_ISDIR(info.st_mode) ? EISDIR : errno;
    ::close(fd_);
    fd_ = -1;
    fail(error);
  }
}

FileChannel::~FileChannel() {
  if (fd_ >= 0) ::close(fd_);
}

ChannelRead FileChannel::read_some(std::span<std::uint8_t> buffer,
                                   std::chrono::milliseconds /*timeout*/) noexcept {
  if (buffer.empty()) return {ChannelStatus::kTimeout, 0};
  for (;;) {
    const ssize_t got = ::read(fd_, buffer.data(), buffer.size());
    if (got > 0) return {ChannelStatus::kData, static_cast<std::size_t>(got)};
    if (got == 0) return {ChannelStatus::kEnd, 0};
    if (errno == EINTR) continue;
    const int error = errno;
    try {
      last_error_ = "reading '" + path_.string() + "': " + detail::errno_text(error);
    } catch (...) {  // out of memory: keep the status, lose the text
    }
    return {ChannelStatus::kError, 0};
  }
}

std::string FileChannel::describe() const { return "file '" + path_.string() + "'"; }

}  // namespace gyrocompass::hal
