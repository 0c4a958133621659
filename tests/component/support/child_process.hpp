#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

namespace gyrocompass::test {

/// A child process started with posix_spawn; its stdout and stderr go to files (no pipe can
/// fill up and block it). The destructor kills a child that is still running.
class ChildProcess {
 public:
  /// Starts argv[0] (a path) with the given arguments and this process's environment.
  explicit ChildProcess(const std::vector<std::string>& argv);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Exit code once the child ended (128 + signal number when killed by a signal), nullopt
  /// when it still runs after `timeout`.
  std::optional<int> wait_for(std::chrono::milliseconds timeout);
  [[nodiscard]] bool running();
  void send_signal(int signal_number);

  [[nodiscard]] std::string stdout_text() const;
  [[nodiscard]] std::string stderr_text() const;

 private:
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
  std::filesystem::path stdout_path_;
  std::filesystem::path stderr_path_;
};

struct ProcessResult {
  int exit_code = -1;  ///< -1 when it timed out (and was killed)
  std::string out;
  std::string err;
};

/// Runs a command to completion (killed after `timeout`).
[[nodiscard]] ProcessResult run_process(
    const std::vector<std::string>& argv,
    std::chrono::milliseconds timeout = std::chrono::seconds(60));

/// A fresh directory under the system temp dir, unique per process and call.
[[nodiscard]] std::filesystem::path make_temp_dir(const std::string& tag);

/// make_temp_dir() that removes the directory when the scope ends, on every path out of a test
/// (a failed ASSERT returns early): no test PKI or recording is left in /tmp.
class ScopedTempDir {
 public:
  explicit ScopedTempDir(const std::string& tag) : path_(make_temp_dir(tag)) {}
  ~ScopedTempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScopedTempDir(const ScopedTempDir&) = delete;
  ScopedTempDir& operator=(const ScopedTempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Number of '\n'-terminated lines in `text` (a last line without '\n' counts too).
[[nodiscard]] std::size_t line_count(const std::string& text);

}  // namespace gyrocompass::test
