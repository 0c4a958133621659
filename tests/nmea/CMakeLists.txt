# NMEA 0183 output: sentence formatting against an independent parser, destinations, sinks
# (UDP loopback, pty), the output policy; and the end-to-end UDP test of `gyrocompass run`
# (DDS domains 170-171, the loopback configuration of tests/component).
gyrocompass_add_gtest(nmea_test
  SOURCES sentences_test.cpp destination_test.cpp sinks_test.cpp output_test.cpp
  LIBS gyrocompass::nmea
  LABELS nmea)
target_include_directories(nmea_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

gyrocompass_add_gtest(nmea_component_test
  SOURCES nmea_fix_test.cpp
  LIBS gyrocompass::component
  LABELS "component;nmea")
target_include_directories(nmea_component_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

gyrocompass_add_gtest(nmea_e2e_test
  SOURCES run_udp_test.cpp
  LIBS gyrocompass::nmea gyrocompass_component_test_support
  LABELS "nmea;e2e")
target_include_directories(nmea_e2e_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(nmea_e2e_test PRIVATE
  GYROCOMPASS_EXE="$<TARGET_FILE:gyrocompass>")
add_dependencies(nmea_e2e_test gyrocompass)
