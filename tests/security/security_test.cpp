// DDS Security: a secured `gyrocompass run` (identity "gyrocompass") publishes Heading; an
// authenticated reader in this test (identity "topside", same CAs) receives it with the right
// values, while an unauthenticated participant (`gyrocompass echo` without security) on the
// same domain receives nothing. The PKI comes from scripts/make-security.sh. Domain 182.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/reader.hpp"
#include "gyrocompass/component/dds/topic.hpp"
#include "gyrocompass/component/dds_security.hpp"
#include "gyrocompass/component/topic_qos.hpp"
#include "gyrocompass/component/topic_types.hpp"
#include "gyrocompass/config/config.hpp"
#include "support/child_process.hpp"
#include "support/dds_test_config.hpp"

namespace gyrocompass {
namespace {

using namespace std::chrono_literals;

const std::string kExe = GYROCOMPASS_EXE;
constexpr std::uint32_t kSecureDomain = gyrocompass::test::domains::kSecurity;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

config::SecurityConfig identity(const std::filesystem::path& pki, const std::string& name) {
  return {.enabled = true,
          .identity_ca = (pki / "identity_ca.pem").string(),
          .identity_certificate = (pki / (name + "_cert.pem")).string(),
          .private_key = (pki / (name + "_key.pem")).string(),
          .permissions_ca = (pki / "permissions_ca.pem").string(),
          .governance = (pki / "governance.p7s").string(),
          .permissions = (pki / "permissions.p7s").string()};
}

TEST(DdsSecurity, AuthenticatedReaderReceivesHeadingAndUnauthenticatedReceivesNothing) {
  // GIVEN a test PKI with identities "gyrocompass" and "topside"
  const test::ScopedTempDir pki_dir("security");
  const std::filesystem::path& pki = pki_dir.path();
  const test::ProcessResult made =
      test::run_process({"/bin/bash", GYROCOMPASS_MAKE_SECURITY, pki.string()}, 60s);
  ASSERT_EQ(made.exit_code, 0) << made.err;
  ASSERT_TRUE(std::filesystem::exists(pki / "gyrocompass.yaml"));
  test::use_loopback_dds_config();
  const std::string id = test::unique_sensor_id("secure");

  // WHEN an unauthenticated echo listens, and a secured gyrocompass publishes (5 s window,
  // simulator at 4x: heading 77 deg, sigma 0.76 * sqrt(30 / 5) = 1.9 deg)
  test::ChildProcess plain_echo({kExe, "echo", "--topic", "Heading", "--domain",
                                 std::to_string(kSecureDomain), "--timeout", "9"});
  test::ChildProcess run({kExe, "run", "--source",
                          "sim://?heading=77&lat=49&seed=3&duration=120&speed=4", "--domain",
                          std::to_string(kSecureDomain), "--window", "5", "--sensor-id", id,
                          "--config", (pki / "gyrocompass.yaml").string()});
  // and this process joins the domain as "topside" (children were started with the plain
  // loopback configuration; only this process's participant uses the topside identity)
  component::select_dds_security(identity(pki, "topside"));
  component::dds::Participant participant(kSecureDomain);
  component::dds::Topic<gyrocompass_Heading> topic(participant, component::kHeadingTopic);
  component::dds::Reader<gyrocompass_Heading> reader(participant, topic,
                                                     component::latest_value_reader_qos(100));
  std::vector<gyrocompass_Heading> headings;
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  auto drain = [&] {
    reader.take([&](const gyrocompass_Heading& h, const dds_sample_info_t&) {
      if (h.sensor_id == nullptr || id != h.sensor_id) return;
      gyrocompass_Heading copy = h;
      copy.sensor_id = nullptr;
      headings.push_back(copy);
    });
  };
  // Until five ALIGNED headings arrived (a condition: the secured handshake may take seconds on
  // a loaded machine; the run lasts up to 30 s of wall time), then the run is stopped.
  const auto aligned_count = [&] {
    return std::count_if(headings.begin(), headings.end(), [](const gyrocompass_Heading& h) {
      return h.state == gyrocompass_ALIGNED;
    });
  };
  while (run.running() && std::chrono::steady_clock::now() < deadline && aligned_count() < 5) {
    static_cast<void>(reader.wait(50ms));
    drain();
  }
  run.send_signal(SIGTERM);
  const std::optional<int> run_code = run.wait_for(10s);
  drain();
  const std::optional<int> echo_code = plain_echo.wait_for(15s);

  // THEN the secured run exits cleanly and the authenticated reader got its aligned Heading
  ASSERT_TRUE(run_code.has_value()) << run.stderr_text();
  EXPECT_EQ(*run_code, 0) << run.stderr_text();
  ASSERT_GE(headings.size(), 5U) << run.stderr_text();
  const gyrocompass_Heading& last = headings.back();
  EXPECT_EQ(last.state, gyrocompass_ALIGNED);
  const double sigma_deg = last.heading_std_rad / kRadPerDeg;
  EXPECT_LT(std::abs(std::fmod(last.heading_deg - 77.0 + 540.0, 360.0) - 180.0), 3.0 * sigma_deg)
      << last.heading_deg;
  // and the unauthenticated participant received nothing: echo timed out (exit 1), no output
  ASSERT_TRUE(echo_code.has_value());
  EXPECT_EQ(*echo_code, 1) << plain_echo.stderr_text();
  EXPECT_EQ(plain_echo.stdout_text(), "");
  EXPECT_NE(plain_echo.stderr_text().find("no sample"), std::string::npos)
      << plain_echo.stderr_text();
}

// `echo --security FILE` joins the secured domain with the security.* YAML that `run --config`
// takes (DDS domain 213), and a file without security.enabled is refused naming it.
TEST(DdsSecurity, EchoWithTheSecurityFileOfRunReceivesTheSecuredHeading) {
  const test::ScopedTempDir pki_dir("security-echo");
  const std::filesystem::path& pki = pki_dir.path();
  const test::ProcessResult made =
      test::run_process({"/bin/bash", GYROCOMPASS_MAKE_SECURITY, pki.string()}, 60s);
  ASSERT_EQ(made.exit_code, 0) << made.err;
  test::use_loopback_dds_config();
  const std::string id = test::unique_sensor_id("secure-echo");
  constexpr std::uint32_t kDomain = gyrocompass::test::domains::kSecurityEchoFile;
  test::ChildProcess echo({kExe, "echo", "--topic", "heading", "--domain", std::to_string(kDomain),
                           "--security", (pki / "topside.yaml").string(), "--fields",
                           "sensor_id,state", "--count", "3", "--timeout", "60"});
  test::ChildProcess run({kExe, "run", "--source",
                          "sim://?heading=77&lat=49&seed=3&duration=30&speed=realtime", "--domain",
                          std::to_string(kDomain), "--window", "5", "--sensor-id", id, "--config",
                          (pki / "gyrocompass.yaml").string()});
  const std::optional<int> echo_code = echo.wait_for(90s);
  ASSERT_TRUE(echo_code.has_value()) << echo.stderr_text();
  EXPECT_EQ(*echo_code, 0) << echo.stderr_text() << run.stderr_text();
  std::istringstream lines(echo.stdout_text());
  std::string line;
  int count = 0;
  while (std::getline(lines, line)) {
    EXPECT_EQ(line.rfind("{\"sensor_id\":\"" + id + "\",\"state\":\"", 0), 0U) << line;
    ++count;
  }
  EXPECT_EQ(count, 3) << echo.stdout_text();

  // A file whose security.enabled is false: one error line naming the file, exit 1.
  const std::string plain = (pki / "plain.yaml").string();
  std::ofstream(plain) << "sensor_id: x\n";
  const test::ProcessResult refused =
      test::run_process({kExe, "echo", "--security", plain, "--timeout", "1"}, 30s);
  EXPECT_EQ(refused.exit_code, 1) << refused.err;
  EXPECT_NE(refused.err.find(plain + ": security.enabled is false"), std::string::npos)
      << refused.err;
}

TEST(DdsSecurity, MissingSecurityFileFailsNamingTheKey) {
  config::SecurityConfig security;
  security.enabled = true;
  try {
    static_cast<void>(component::security_fragment(security));
    FAIL() << "expected a ConfigError";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("security.identity_ca"), std::string::npos) << e.what();
  }
  security.identity_ca = "/nonexistent/ca.pem";
  try {
    static_cast<void>(component::security_fragment(security));
    FAIL() << "expected a ConfigError";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gyrocompass
