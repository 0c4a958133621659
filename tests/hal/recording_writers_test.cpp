#include "gyrocompass/hal/recording_writers.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <string>

#include "frame_builder.hpp"
#include "gyrocompass/hal/csv_file_source.hpp"
#include "gyrocompass/hal/file_channel.hpp"
#include "gyrocompass/hal/kvh_stream_source.hpp"
#include "gyrocompass/hal/source_error.hpp"
#include "temp_dir.hpp"

namespace gyrocompass::hal {
namespace {

using std::chrono::milliseconds;

TEST(RecordingWriters, KvhRecordingCopiesTheBytesExactly) {
  test::TempDir dir;
  auto bytes = test::make_stream(1000);
  bytes.insert(bytes.begin(), {0x01, 0x02, 0x03});  // raw means raw: garbage is kept
  test::write_file(dir / "in.kvh", bytes);
  FileChannel channel(dir / "in.kvh");
  EXPECT_EQ(write_kvh_recording(channel, dir / "out.kvh"), bytes.size());
  EXPECT_EQ(test::read_file(dir / "out.kvh"), bytes);
  EXPECT_FALSE(std::filesystem::exists(dir / "out.kvh.tmp"));
}

TEST(RecordingWriters, KvhRecordingStopsAtMaxBytes) {
  test::TempDir dir;
  test::write_file(dir / "in.kvh", test::make_stream(10));
  FileChannel channel(dir / "in.kvh");
  EXPECT_EQ(write_kvh_recording(channel, dir / "out.kvh", 100), 100u);
  EXPECT_EQ(std::filesystem::file_size(dir / "out.kvh"), 100u);
}

TEST(RecordingWriters, CsvRecordingRoundTripsThroughTheCsvSource) {
  // GIVEN 500 decoded frames WHEN written as CSV and read back THEN the same samples (%.9e)
  test::TempDir dir;
  test::write_file(dir / "in.kvh", test::make_stream(500));
  KvhStreamSource kvh(std::make_unique<FileChannel>(dir / "in.kvh"), {});
  EXPECT_EQ(write_csv_recording(kvh, dir / "out.csv"), 500u);

  std::ifstream text(dir / "out.csv");
  std::string header;
  std::string first;
  std::getline(text, header);
  std::getline(text, first);
  EXPECT_EQ(header, "t_s,gx,gy,gz,ax,ay,az");
  // float32 deltas 1e-5, 2e-5, 3e-5 rad at 1000 Hz; accel -1 g
  EXPECT_EQ(first,
            "0.000000000e+00,9.999999747e-03,1.999999949e-02,2.999999924e-02,"
            "0.000000000e+00,0.000000000e+00,-9.806650000e+00");

  KvhStreamSource again(std::make_unique<FileChannel>(dir / "in.kvh"), {});
  CsvFileSource csv(dir / "out.csv");
  ImuSample a;
  ImuSample b;
  int count = 0;
  while (again.read(a, milliseconds(100)) == ReadStatus::kSample) {
    ASSERT_EQ(csv.read(b, milliseconds(100)), ReadStatus::kSample);
    ASSERT_EQ(a.t_ns, b.t_ns);
    for (std::size_t i = 0; i < 3; ++i) {
      ASSERT_NEAR(b.gyro_rad_s[i], a.gyro_rad_s[i], 1e-9 * std::abs(a.gyro_rad_s[i]));
      ASSERT_NEAR(b.accel_m_s2[i], a.accel_m_s2[i], 1e-9 * std::abs(a.accel_m_s2[i]));
    }
    ++count;
  }
  EXPECT_EQ(count, 500);
  EXPECT_EQ(csv.read(b, milliseconds(0)), ReadStatus::kEndOfStream);
  EXPECT_EQ(csv.health().parse_errors, 0u);
}

TEST(RecordingWriters, UnwritablePathIsNamed) {
  test::TempDir dir;
  test::write_file(dir / "in.kvh", test::make_stream(3));
  FileChannel channel(dir / "in.kvh");
  try {
    (void)write_kvh_recording(channel, "/nonexistent/dir/out.kvh");
    FAIL() << "wrote into a missing directory";
  } catch (const SourceError& e) {
    EXPECT_STREQ(
        e.what(),
        "cannot write IMU recording '/nonexistent/dir/out.kvh': No such file or directory");
  }
  KvhStreamSource source(std::make_unique<FileChannel>(dir / "in.kvh"), {});
  EXPECT_THROW((void)write_csv_recording(source, dir.path()), SourceError);  // a directory
}

}  // namespace
}  // namespace gyrocompass::hal
