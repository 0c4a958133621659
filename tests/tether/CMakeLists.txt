# DDS for tethers and redundancy (docs/qos.md, docs/tether.md).
#   qos:        QoS per topic kind, writer listeners -> Health, the tether profile (in-process DDS)
#   redundancy: two `gyrocompass run` with EXCLUSIVE ownership, failover time (child processes)
#   tether:     two network namespaces, veth at 100 kbit/s (tc tbf), 0 % and 10 % loss (root)
# Loopback DDS configuration of tests/component; domains from tests/component/support/dds_domains.hpp.

gyrocompass_add_gtest(gyrocompass_qos_tests
  SOURCES qos_listener_test.cpp dds_profile_test.cpp dds_config_keys_test.cpp
  LIBS gyrocompass::component gyrocompass_component_test_support GTest::gmock
  LABELS component)

gyrocompass_add_gtest(gyrocompass_redundancy_tests
  SOURCES redundancy_test.cpp
  LIBS gyrocompass::component gyrocompass_component_test_support
  LABELS redundancy
  # Failover is timed against a 1 s lease: run alone, not beside the sanitized suite.
  PROPERTIES RUN_SERIAL TRUE)
target_compile_definitions(gyrocompass_redundancy_tests PRIVATE
  GYROCOMPASS_EXE="$<TARGET_FILE:gyrocompass>")
add_dependencies(gyrocompass_redundancy_tests gyrocompass)

# Topside receiver of the tether test: counts Heading samples, their age and stale ones.
add_executable(gyrocompass_tether_receiver tether_receiver.cpp)
target_link_libraries(gyrocompass_tether_receiver PRIVATE gyrocompass::component)
gyrocompass_warnings(gyrocompass_tether_receiver)

gyrocompass_test_program(ip iproute2 "the tether test (tether.netns_100kbit)")
gyrocompass_test_program(tc iproute2 "the tether test (tether.netns_100kbit)")
gyrocompass_test_program(python3 python3 "the tether test (tether.netns_100kbit)")
set(GYROCOMPASS_TETHER_SKIP 77)
add_test(NAME tether.netns_100kbit
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/tether_netns_test.sh"
    "$<TARGET_FILE:gyrocompass>" "$<TARGET_FILE:gyrocompass_tether_receiver>")
set_tests_properties(tether.netns_100kbit PROPERTIES
  LABELS "tether;system"
  SKIP_RETURN_CODE ${GYROCOMPASS_TETHER_SKIP}
  TIMEOUT 120
  RUN_SERIAL TRUE)
