#pragma once
// Atomic replacement of a file: the new contents go to a temporary file of its own in the same
// directory, which is written, fsync'ed and renamed over the target, and the directory is
// fsync'ed after the rename. Another process, and a kill -9 of the writer at any moment, sees
// the old file or the new one, never a part of the new one (rename(2) is atomic within a
// file system; the fsyncs make the same hold after a power loss on a journalling file system).
// A kill -9 before the rename can leave the temporary file ("<dir>/.<name>.tmp-<pid>-<n>")
// behind; the target is untouched. Every file gyrocompass writes goes through this.
//
// POSIX only; header-only so that every layer can use it without a new link dependency.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>

namespace gyrocompass::common {

/// Error of an atomic write: what failed, the path and the errno text.
class AtomicFileError : public std::system_error {
 public:
  AtomicFileError(int error, const std::string& what)
      : std::system_error(error, std::generic_category(), what) {}
};

/// Writes `path` atomically: construct (creates the temporary file), write() any number of
/// times, commit() (fsync, rename, fsync of the directory). Destroyed without commit() (an
/// exception on the way), the temporary file is removed and `path` keeps its old contents.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path) : path_(std::move(path)) {
    static std::atomic<unsigned> counter{0};
    const std::filesystem::path dir = path_.has_parent_path() ? path_.parent_path() : ".";
    temp_ = dir / ("." + path_.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                   std::to_string(counter.fetch_add(1)));
    // 0666 & ~umask, as a plain open of the target would give.
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);  // NOLINT
    if (fd_ < 0) fail("cannot create", temp_);
  }
  ~AtomicFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_) ::unlink(temp_.c_str());
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Buffered (64 KiB): small writes cost no system call each.
  void write(const void* data, std::size_t size) {
    if (buffer_.size() + size > kBufferSize) flush();
    if (size >= kBufferSize) {
      write_all(static_cast<const char*>(data), size);
    } else {
      buffer_.append(static_cast<const char*>(data), size);
    }
  }
  void write(std::string_view text) { write(text.data(), text.size()); }

  /// Makes the new contents durable and puts them in place of `path`.
  void commit() {
    flush();
    if (::fsync(fd_) != 0) fail("cannot fsync", temp_);
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail("cannot close", temp_);
    if (::rename(temp_.c_str(), path_.c_str()) != 0) fail("cannot rename to", path_);
    committed_ = true;
    // The rename itself is durable once the directory is; a failure here leaves the new file
    // in place, so it is not an error of the write.
    const std::filesystem::path dir = path_.has_parent_path() ? path_.parent_path() : ".";
    const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);  // NOLINT
    if (dir_fd >= 0) {
      (void)::fsync(dir_fd);
      ::close(dir_fd);
    }
  }

  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }
  [[nodiscard]] const std::filesystem::path& temp_path() const noexcept { return temp_; }

 private:
  static constexpr std::size_t kBufferSize = std::size_t{64} * 1024;

  void flush() {
    write_all(buffer_.data(), buffer_.size());
    buffer_.clear();
  }
  void write_all(const char* p, std::size_t size) {
    while (size > 0) {
      const ssize_t n = ::write(fd_, p, size);
      if (n < 0) {
        if (errno == EINTR) continue;
        fail("cannot write", temp_);
      }
      p += n;
      size -= static_cast<std::size_t>(n);
    }
  }

  [[noreturn]] static void fail(const char* what, const std::filesystem::path& p) {
    const int error = errno;
    throw AtomicFileError(error, std::string(what) + " '" + p.string() + "'");
  }

  std::filesystem::path path_;
  std::filesystem::path temp_;
  std::string buffer_;
  int fd_ = -1;
  bool committed_ = false;
};

/// The whole of `contents` into `path`, atomically (see AtomicFile). Throws AtomicFileError.
inline void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  AtomicFile file(path);
  file.write(contents);
  file.commit();
}

}  // namespace gyrocompass::common
