#pragma once

// The one list of the DDS domain ids the tests use. Every DDS test (in-process or through a
// child `gyrocompass run`) takes its domain from here, so that two tests that ctest runs at the
// same time (-j2) never share a domain: a test that counts samples sees only its own. The
// static_assert below fails the build when two entries share an id. Tests driven by scripts get
// their domain as an argument from CMake, which reads it from this file
// (gyrocompass_test_domain() in tests/CMakeLists.txt), so it is listed here too.
//
// A new DDS test: add an entry with an unused id and add it to kAll.
// Not listed: the tether test (tests/tether/tether_netns_test.sh) runs on domains 1 and 2 inside
// network namespaces of its own; the container test (scripts/test-container.sh) runs after the
// suite; config and CLI tests that only check the rejection of an id (233, 300) open no domain.

#include <algorithm>
#include <array>
#include <cstdint>

namespace gyrocompass::test::domains {

// tests/component/dds_wrapper_test.cpp
inline constexpr std::uint32_t kWrapperRoundTrip = 150;
inline constexpr std::uint32_t kWrapperLateJoiner = 151;
inline constexpr std::uint32_t kWrapperEntity = 152;
inline constexpr std::uint32_t kWrapperTopicError = 153;
// tests/component/component_test.cpp
inline constexpr std::uint32_t kComponentPacing = 154;
inline constexpr std::uint32_t kComponentHealth = 155;
inline constexpr std::uint32_t kComponentStall = 156;
inline constexpr std::uint32_t kComponentStop = 157;
inline constexpr std::uint32_t kComponentDeterminism = 158;
// tests/component/e2e_test.cpp
inline constexpr std::uint32_t kE2eRun = 160;
inline constexpr std::uint32_t kE2eFilter = 161;
inline constexpr std::uint32_t kE2eNorthFinding = 162;
inline constexpr std::uint32_t kE2eEcho = 164;
inline constexpr std::uint32_t kE2eSignalTerm = 163;
inline constexpr std::uint32_t kE2eSignal = 165;  // SIGINT; SIGTERM was 165 + 1, the late joiner's
inline constexpr std::uint32_t kE2eLateJoiner = 166;
inline constexpr std::uint32_t kE2eLateJoinerEcho = 167;
inline constexpr std::uint32_t kE2eMaxAge = 168;
inline constexpr std::uint32_t kE2eEchoTable = 169;
// tests/tether/qos_listener_test.cpp
inline constexpr std::uint32_t kQosIncompatible = 170;
inline constexpr std::uint32_t kQosDeadline = 171;
inline constexpr std::uint32_t kQosLifespan = 172;
// tests/tether/redundancy_test.cpp
inline constexpr std::uint32_t kRedundancyStop = 174;
inline constexpr std::uint32_t kRedundancyFreeze = 175;
// tests/nmea/run_udp_test.cpp (were 170-171, shared with the QoS tests)
inline constexpr std::uint32_t kNmeaRunInvalid = 176;
inline constexpr std::uint32_t kNmeaRunSilent = 177;
// tests/interop/fastdds_interop_test.cpp, ros2_mirror_test.cpp
inline constexpr std::uint32_t kInteropTopics = 180;
inline constexpr std::uint32_t kInteropRosMirror = 181;
inline constexpr std::uint32_t kRos2Mirror = 183;
// tests/security/security_test.cpp
inline constexpr std::uint32_t kSecurity = 182;
inline constexpr std::uint32_t kSecurityEchoFile = 213;
// tests/component/inputs_dds_test.cpp
inline constexpr std::uint32_t kInputsLateJoiner = 190;
inline constexpr std::uint32_t kInputsFileCalibration = 191;
inline constexpr std::uint32_t kInputs = 192;
inline constexpr std::uint32_t kInputsCampaign = 193;
inline constexpr std::uint32_t kInputsNorthFinding = 194;
// tests/component/aiding_dds_test.cpp
inline constexpr std::uint32_t kAidingInputs = 184;
inline constexpr std::uint32_t kAidingTriad = 185;
inline constexpr std::uint32_t kAidingNavigation = 186;
// tests/component/aiding_cli.sh (domain passed by CMake)
inline constexpr std::uint32_t kAidingCli = 187;
// tests/interop/fastdds_aiding_test.cpp
inline constexpr std::uint32_t kFastDdsAidingInputs = 188;
inline constexpr std::uint32_t kFastDdsNavigation = 189;
// tests/component/cli_test.cpp (were 161-163, shared with e2e)
inline constexpr std::uint32_t kCliBadSource = 195;
inline constexpr std::uint32_t kCliGarbage = 196;
inline constexpr std::uint32_t kCliEmpty = 197;
// scripts, domain passed by CMake: tests/component/inputs_cli.sh (was 194, shared)
inline constexpr std::uint32_t kInputsCli = 198;
// tests/replay/replay_test.cpp (run + echo golden)
inline constexpr std::uint32_t kReplayRunEcho = 200;
// tests/nmea/clients: gpsd_test.sh, pynmea2_test.py (uses this and the next id)
inline constexpr std::uint32_t kNmeaGpsd = 210;
inline constexpr std::uint32_t kNmeaPynmea2 = 211;
inline constexpr std::uint32_t kNmeaPynmea2Second = 212;
// tests/component/monitor_tmux.sh (uses this and the next id)
inline constexpr std::uint32_t kMonitorTmux = 214;
inline constexpr std::uint32_t kMonitorTmuxSecond = 215;
inline constexpr std::uint32_t kMonitorTmuxNavigation = 216;  // its Navigation phase
// tests/soak (gyrocompass_soak_2min), tests/faults/input_flood_test.sh (ids set in their
// CMakeLists.txt / script)
inline constexpr std::uint32_t kSoak = 223;
inline constexpr std::uint32_t kInputFlood = 224;
// tests/interop/fastdds_inputs_test.cpp, fastdds_status_topics_test.cpp,
// ros2_layout_reader_test.cpp (constants in those files)
inline constexpr std::uint32_t kFastDdsInputs = 230;
inline constexpr std::uint32_t kFastDdsStatusTopics = 231;
inline constexpr std::uint32_t kRos2LayoutReader = 232;

inline constexpr std::array kAll{
    kWrapperRoundTrip,
    kWrapperLateJoiner,
    kWrapperEntity,
    kWrapperTopicError,
    kComponentPacing,
    kComponentHealth,
    kComponentStall,
    kComponentStop,
    kComponentDeterminism,
    kE2eRun,
    kE2eFilter,
    kE2eNorthFinding,
    kE2eEcho,
    kE2eSignal,
    kE2eSignalTerm,
    kE2eLateJoiner,
    kE2eLateJoinerEcho,
    kE2eMaxAge,
    kE2eEchoTable,
    kQosIncompatible,
    kQosDeadline,
    kQosLifespan,
    kRedundancyStop,
    kRedundancyFreeze,
    kNmeaRunInvalid,
    kNmeaRunSilent,
    kInteropTopics,
    kInteropRosMirror,
    kRos2Mirror,
    kSecurity,
    kSecurityEchoFile,
    kInputsLateJoiner,
    kInputsFileCalibration,
    kInputs,
    kInputsCampaign,
    kInputsNorthFinding,
    kAidingInputs,
    kAidingTriad,
    kAidingNavigation,
    kAidingCli,
    kFastDdsAidingInputs,
    kFastDdsNavigation,
    kCliBadSource,
    kCliGarbage,
    kCliEmpty,
    kInputsCli,
    kReplayRunEcho,
    kSoak,
    kInputFlood,
    kFastDdsInputs,
    kFastDdsStatusTopics,
    kRos2LayoutReader,
    kNmeaGpsd,
    kNmeaPynmea2,
    kNmeaPynmea2Second,
    kMonitorTmux,
    kMonitorTmuxSecond,
    kMonitorTmuxNavigation,
};

consteval bool all_distinct() {
  auto ids = kAll;
  std::sort(ids.begin(), ids.end());
  return std::adjacent_find(ids.begin(), ids.end()) == ids.end() &&
         std::all_of(ids.begin(), ids.end(), [](std::uint32_t id) { return id <= 232; });
}
static_assert(all_distinct(), "two tests share a DDS domain id (or one is above 232)");

}  // namespace gyrocompass::test::domains
