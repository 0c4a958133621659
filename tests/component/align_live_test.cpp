// `gyrocompass align` on a live serial device (issue 13, item 2): a fake KVH 1750 behind a
// pseudo-terminal, the executable as a child process. The result comes once ALIGNED.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "fake_kvh_device.hpp"
#include "gyrocompass/hal/sim/sim_frame_generator.hpp"
#include "support/child_process.hpp"

namespace gyrocompass {
namespace {

TEST(AlignLive, GivenASerialDeviceThenAlignReturnsOnceAlignedWithinTheWindowPlus5s) {
  // GIVEN a simulated static KVH 1750 at 49 N, heading 123.4 deg, behind a pty at 1 kHz
  hal::sim::SimConfig truth;
  truth.heading_deg = 123.4;
  truth.lat_deg = 49.0;
  truth.duration_s = 0.0;
  truth.seed = 5;
  hal::sim::SimFrameGenerator generator(truth);
  const test::ScopedTempDir scoped("align-live");
  const std::filesystem::path& dir = scoped.path();
  hal::test::FakeKvhDevice::Options options;
  options.rate_hz = 1000.0;
  options.frame_source = [&generator](std::uint64_t) { return generator.next(); };
  hal::test::FakeKvhDevice device(dir / "ttyUSB0", options);
  // WHEN align reads it with a 5 s window
  const auto start = std::chrono::steady_clock::now();
  const test::ProcessResult r = test::run_process(
      {GYROCOMPASS_EXE, "align", "--source", "serial://" + (dir / "ttyUSB0").string(), "--lat",
       "49", "--window", "5", "--method", "triad", "--json"},
      std::chrono::seconds(60));
  const double waited_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // THEN it prints the ALIGNED result and exits 0 within the window + 5 s
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LT(waited_s, 10.0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("state"), "ALIGNED");
  EXPECT_EQ(j.at("end"), "aligned");
  const double error_deg =
      std::abs(std::remainder(j.at("heading_deg").get<double>() - 123.4, 360.0));
  EXPECT_LT(error_deg, 3.0 * j.at("heading_std_deg").get<double>()) << r.out;
  EXPECT_NE(r.err.find("align: "), std::string::npos) << "progress on stderr: " << r.err;
}

}  // namespace
}  // namespace gyrocompass
