// Atomic file writes (common/atomic_file.hpp) and the kill -9 test of issue 15 item 5: a child
// process rewrites a file in a loop and is killed with SIGKILL at a random moment; the file
// must then be the old or the new version, whole, never a torn one. Done for the calibration
// file (tools::save_calibration, what `calibrate --out` writes) and for a large file through
// common::AtomicFile directly (what the recording, CSV and YAML writers use).
#include "gyrocompass/common/atomic_file.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>

#include "gyrocompass/tools/calibration_file.hpp"

namespace gyrocompass {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = fs::temp_directory_path() /
            ("gyrocompass_atomic_" + std::to_string(::getpid()) + "_" + std::to_string(rd()));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] fs::path operator/(const std::string& name) const { return path_ / name; }
  [[nodiscard]] const fs::path& path() const { return path_; }
  [[nodiscard]] std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(path_), {}));
  }

 private:
  fs::path path_;
};

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicFile, ReplacesTheFileAndLeavesNothingElse) {
  TempDir dir;
  common::write_file_atomically(dir / "f.txt", "old");
  common::write_file_atomically(dir / "f.txt", "new contents");
  EXPECT_EQ(read_all(dir / "f.txt"), "new contents");
  EXPECT_EQ(dir.entries(), 1u);
}

TEST(AtomicFile, WithoutCommitTheOldFileStaysAndTheTemporaryGoes) {
  TempDir dir;
  common::write_file_atomically(dir / "f.txt", "old");
  {
    common::AtomicFile f(dir / "f.txt");
    f.write(std::string(200000, 'x'));  // more than the buffer: part of it reached the disk
    EXPECT_TRUE(fs::exists(f.temp_path()));
  }  // e.g. an exception before commit()
  EXPECT_EQ(read_all(dir / "f.txt"), "old");
  EXPECT_EQ(dir.entries(), 1u);
}

TEST(AtomicFile, ModeIsAPlainFilesAndErrorsNameThePath) {
  TempDir dir;
  const mode_t old_mask = ::umask(022);
  common::write_file_atomically(dir / "f.txt", "x");
  ::umask(old_mask);
  struct stat st {};
  ASSERT_EQ(::stat((dir / "f.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
  try {
    common::write_file_atomically(dir / "no_such_dir" / "f.txt", "x");
    FAIL() << "no error";
  } catch (const common::AtomicFileError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_dir"), std::string::npos) << e.what();
  }
}

TEST(AtomicFile, SaveCalibrationErrorIsACalibrationFileError) {
  TempDir dir;
  EXPECT_THROW(tools::save_calibration(tools::CalibrationFile{}, (dir / "x" / "cal.yaml").string()),
               tools::CalibrationFileError);
}

// Forks a child that runs `write(i)` for i = 0, 1, 2, ... until killed, and kills it with
// SIGKILL `rounds` times, calling `check()` after each kill. The child reports every finished
// write through a pipe; the parent waits for one or two of them (so the file has been replaced
// at least once, however slow a loaded machine under ASan is), then kills it after a random
// delay, mostly in the middle of a later write.
template <typename Write, typename Check>
void kill_while_writing(int rounds, int max_delay_us, Write write, Check check) {
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> delay_us(0, max_delay_us);
  std::uniform_int_distribution<int> writes_first(1, 2);
  for (int round = 0; round < rounds; ++round) {
    int done[2] = {-1, -1};
    ASSERT_EQ(::pipe(done), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::close(done[0]);
      for (unsigned i = static_cast<unsigned>(round);; ++i) {
        write(i);
        const char one = 1;
        if (::write(done[1], &one, 1) != 1) ::_exit(3);
      }
    }
    ::close(done[1]);
    const int wanted = writes_first(rng);
    int finished = 0;
    char byte = 0;
    while (finished < wanted && ::read(done[0], &byte, 1) == 1) ++finished;
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ::close(done[0]);
    // Killed, not exited: the write loop never ends by itself (an exception would abort).
    ASSERT_TRUE(WIFSIGNALED(status)) << "child status " << status;
    ASSERT_EQ(WTERMSIG(status), SIGKILL);
    ASSERT_EQ(finished, wanted) << "the child stopped writing";
    check(round);
  }
}

tools::CalibrationFile calibration(char tag, std::size_t size) {
  tools::CalibrationFile f;
  f.method = std::string(1, tag);
  f.source = std::string(size, tag);  // a long text so that a write takes a while
  f.gyro_bias_rad_s = Eigen::Vector3d(1e-6, tag == 'a' ? 2e-7 : -3e-7, 0.0);
  f.accel_bias_m_s2 = Eigen::Vector3d(0.001, 0.0, tag == 'a' ? 0.002 : -0.004);
  return f;
}

TEST(AtomicFileKill, CalibrationFileIsTheOldOrTheNewAfterKill9) {
  TempDir dir;
  const std::string path = (dir / "cal.yaml").string();
  const tools::CalibrationFile a = calibration('a', 100000);
  const tools::CalibrationFile b = calibration('b', 300000);
  tools::save_calibration(a, path);
  int seen_a = 0;
  int seen_b = 0;
  kill_while_writing(
      150, 20000, [&](unsigned i) { tools::save_calibration(i % 2 == 0 ? b : a, path); },
      [&](int round) {
        tools::CalibrationFile got;
        ASSERT_NO_THROW(got = tools::load_calibration(path)) << "round " << round;
        const bool is_a = got == a;
        const bool is_b = got == b;
        ASSERT_TRUE(is_a || is_b) << "round " << round << ": a torn calibration file";
        seen_a += is_a ? 1 : 0;
        seen_b += is_b ? 1 : 0;
      });
  // Both versions were seen: the kills landed while the child was writing.
  EXPECT_GT(seen_a, 0);
  EXPECT_GT(seen_b, 0);
  // A kill before the rename may leave the child's temporary file; never another target.
  std::size_t targets = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) {
    if (e.path().filename() == "cal.yaml") ++targets;
  }
  EXPECT_EQ(targets, 1u);
}

TEST(AtomicFileKill, LargeFileIsTheOldOrTheNewAfterKill9) {
  TempDir dir;
  const fs::path path = dir / "big.bin";
  // 4 MiB of one letter between a header and a trailer: a torn file is shorter, mixed or
  // without the trailer.
  auto contents = [](char c) { return "begin " + std::string(4 << 20, c) + " end"; };
  const std::string a = contents('a');
  const std::string b = contents('b');
  common::write_file_atomically(path, a);
  int seen_a = 0;
  int seen_b = 0;
  kill_while_writing(
      60, 60000,
      [&](unsigned i) {
        common::AtomicFile f(path);
        const std::string& s = i % 2 == 0 ? b : a;
        for (std::size_t off = 0; off < s.size(); off += 4096) {
          f.write(s.data() + off, std::min<std::size_t>(4096, s.size() - off));
        }
        f.commit();
      },
      [&](int round) {
        const std::string got = read_all(path);
        ASSERT_TRUE(got == a || got == b) << "round " << round << ": " << got.size() << " bytes";
        seen_a += got == a ? 1 : 0;
        seen_b += got == b ? 1 : 0;
      });
  EXPECT_GT(seen_a, 0);
  EXPECT_GT(seen_b, 0);
}

}  // namespace
}  // namespace gyrocompass
