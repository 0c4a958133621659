#include "gyrocompass/hal/file_channel.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <string>

#include "gyrocompass/hal/source_error.hpp"
#include "temp_dir.hpp"

namespace gyrocompass::hal {
namespace {

using std::chrono::milliseconds;

std::string open_error(const std::filesystem::path& path) {
  try {
    FileChannel channel(path);
  } catch (const SourceError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(FileChannel, ReadsAllBytesThenEnds) {
  test::TempDir dir;
  std::vector<std::uint8_t> bytes(1000);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(i * 7);
  test::write_file(dir / "a.kvh", bytes);
  FileChannel channel(dir / "a.kvh");
  std::vector<std::uint8_t> got;
  std::array<std::uint8_t, 333> buffer{};
  for (;;) {
    const auto read = channel.read_some(buffer, milliseconds(0));
    if (read.status == ChannelStatus::kEnd) break;
    ASSERT_EQ(read.status, ChannelStatus::kData);
    got.insert(got.end(), buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(read.bytes));
  }
  EXPECT_EQ(got, bytes);
  EXPECT_EQ(channel.read_some(buffer, milliseconds(0)).status, ChannelStatus::kEnd);
  EXPECT_EQ(channel.last_error(), "");
  EXPECT_EQ(channel.describe(), "file '" + (dir / "a.kvh").string() + "'");
}

TEST(FileChannel, MissingFileNamesPathAndReason) {
  EXPECT_EQ(open_error("/nonexistent/dir/run.kvh"),
            "cannot open IMU recording '/nonexistent/dir/run.kvh': No such file or directory");
}

TEST(FileChannel, DirectoryIsRejected) {
  test::TempDir dir;
  EXPECT_EQ(open_error(dir.path()),
            "cannot open IMU recording '" + dir.path().string() + "': Is a directory");
}

TEST(FileChannel, UnreadableFileIsRejected) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads any file";
  test::TempDir dir;
  test::write_file(dir / "secret.kvh", {1, 2, 3});
  ::chmod((dir / "secret.kvh").c_str(), 0);
  EXPECT_EQ(open_error(dir / "secret.kvh"),
            "cannot open IMU recording '" + (dir / "secret.kvh").string() + "': Permission denied");
}

}  // namespace
}  // namespace gyrocompass::hal
