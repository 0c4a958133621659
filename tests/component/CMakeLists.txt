# Component tests.
#   component: DDS wrappers, topic conversions, timing, the Component loop (in-process DDS)
#   cli:       the gyrocompass executable's subcommands and error handling (child processes)
#   e2e:       simulate -> run (child process) -> a DDS reader in the test
# DDS tests point CYCLONEDDS_URI at cyclonedds-loopback.xml (see that file and docs/topics.md)
# and use a domain id of their own, every one from the list support/dds_domains.hpp.

add_subdirectory(config)

set(GYROCOMPASS_TEST_CYCLONEDDS_XML "${CMAKE_CURRENT_SOURCE_DIR}/cyclonedds-loopback.xml")

add_library(gyrocompass_component_test_support STATIC support/child_process.cpp)
target_include_directories(gyrocompass_component_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(gyrocompass_component_test_support PUBLIC
  GYROCOMPASS_TEST_CYCLONEDDS_XML="${GYROCOMPASS_TEST_CYCLONEDDS_XML}")
gyrocompass_warnings(gyrocompass_component_test_support)

gyrocompass_add_gtest(gyrocompass_component_tests
  SOURCES
    component_test.cpp
    dds_wrapper_test.cpp
    message_conversion_test.cpp
    message_json_test.cpp
    echo_table_test.cpp
    monitor_test.cpp
    stale_filter_test.cpp
    timing_test.cpp
  LIBS gyrocompass::component gyrocompass_component_test_support
  LABELS component)

# Inputs of the running component (Command, Position, Calibration, the campaign, north finding;
# Velocity, Depth and the Navigation output), domains 190-194 and 184-186.
gyrocompass_add_gtest(gyrocompass_inputs_tests
  SOURCES
    aiding_dds_test.cpp
    aiding_validation_test.cpp
    navigation_message_test.cpp
    input_health_test.cpp
    input_validation_test.cpp
    inputs_dds_test.cpp
  LIBS gyrocompass::component gyrocompass::hal_sim gyrocompass_component_test_support
  LABELS component)

# `gyrocompass send` against `gyrocompass run` (child processes).
gyrocompass_test_domain(inputs_cli_domain InputsCli)
add_test(NAME gyrocompass_inputs_cli
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/inputs_cli.sh $<TARGET_FILE:gyrocompass>
          ${GYROCOMPASS_TEST_CYCLONEDDS_XML} ${inputs_cli_domain})
set_tests_properties(gyrocompass_inputs_cli PROPERTIES LABELS "cli;e2e" TIMEOUT 120)

# `gyrocompass send --topic Velocity|Depth` against `gyrocompass run` (filter; child processes).
gyrocompass_test_domain(aiding_cli_domain AidingCli)
add_test(NAME gyrocompass_aiding_cli
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/aiding_cli.sh $<TARGET_FILE:gyrocompass>
          ${GYROCOMPASS_TEST_CYCLONEDDS_XML} ${aiding_cli_domain})
set_tests_properties(gyrocompass_aiding_cli PROPERTIES LABELS "cli;e2e" TIMEOUT 300)

gyrocompass_add_gtest(gyrocompass_cli_tests
  SOURCES cli_test.cpp
  LIBS gyrocompass_component_test_support nlohmann_json::nlohmann_json
  LABELS cli)
target_compile_definitions(gyrocompass_cli_tests PRIVATE
  GYROCOMPASS_EXE="$<TARGET_FILE:gyrocompass>")
add_dependencies(gyrocompass_cli_tests gyrocompass)

gyrocompass_add_gtest(gyrocompass_e2e_tests
  SOURCES e2e_test.cpp
  LIBS gyrocompass::component gyrocompass_component_test_support
  LABELS e2e)
target_compile_definitions(gyrocompass_e2e_tests PRIVATE
  GYROCOMPASS_EXE="$<TARGET_FILE:gyrocompass>")
add_dependencies(gyrocompass_e2e_tests gyrocompass)

# `align` on a live serial device (the fake KVH 1750 of tests/hal behind a pty).
gyrocompass_add_gtest(gyrocompass_align_live_tests
  SOURCES align_live_test.cpp
  LIBS gyrocompass_component_test_support gyrocompass_fake_kvh_device gyrocompass::hal_sim
       nlohmann_json::nlohmann_json
  LABELS "cli;io")
target_include_directories(gyrocompass_align_live_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../hal")
target_compile_definitions(gyrocompass_align_live_tests PRIVATE
  GYROCOMPASS_EXE="$<TARGET_FILE:gyrocompass>")
add_dependencies(gyrocompass_align_live_tests gyrocompass)

gyrocompass_test_program(tmux tmux "the monitor test (gyrocompass_monitor_tmux)")
# `gyrocompass monitor` in tmux against two `run`s (two DDS domains; docs/monitor.md).
gyrocompass_test_domain(monitor_domain MonitorTmux)
gyrocompass_test_domain(monitor_nav_domain MonitorTmuxNavigation)
add_test(NAME gyrocompass_monitor_tmux
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/monitor_tmux.sh $<TARGET_FILE:gyrocompass>
          ${GYROCOMPASS_TEST_CYCLONEDDS_XML} ${monitor_domain} ${monitor_nav_domain})
set_tests_properties(gyrocompass_monitor_tmux PROPERTIES LABELS "cli;e2e;clients" TIMEOUT 600
  SKIP_RETURN_CODE 77)
