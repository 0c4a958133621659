#pragma once

#include <unistd.h>

#include <cstdlib>
#include <string>

#include "support/dds_domains.hpp"

namespace gyrocompass::test {

/// Points Cyclone DDS (and every child process started afterwards) at
/// tests/component/cyclonedds-loopback.xml: loopback only, unicast discovery to 127.0.0.1, so
/// the tests need no multicast and send nothing off the host. Overrides a CYCLONEDDS_URI of the
/// caller's shell on purpose (a tether configuration must not leak into tests). Call before the
/// first participant is created.
inline void use_loopback_dds_config() {
  ::setenv("CYCLONEDDS_URI", "file://" GYROCOMPASS_TEST_CYCLONEDDS_XML, 1);
}

/// A sensor_id unique to this test process, so that a test only counts its own samples even if
/// another build's tests share the domain.
inline std::string unique_sensor_id(const std::string& tag) {
  return "test-" + tag + "-" + std::to_string(::getpid());
}

}  // namespace gyrocompass::test
