# NMEA 0183 output: sentence formatting against an independent parser, destinations, sinks
# (UDP loopback, pty), the output policy; and the end-to-end UDP test of `gyrocompass run`
# (the loopback configuration of tests/component). DDS domains: every one from
# tests/component/support/dds_domains.hpp.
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

# Real NMEA clients (docs/nmea.md): gpsd + gpspipe read `run`'s UDP output with talker IN;
# pynmea2 parses every sentence. Each exits 77 (skipped, with
# the reason) only when its client is missing or gpsd cannot start for a reason it names.
gyrocompass_test_program(gpsd gpsd "the gpsd client test (nmea_client.gpsd)")
gyrocompass_test_program(gpspipe gpsd-clients "the gpsd client test (nmea_client.gpsd)")
gyrocompass_test_domain(gpsd_domain NmeaGpsd)
gyrocompass_test_domain(pynmea2_domain NmeaPynmea2)
set(nmea_client_dds_xml "${PROJECT_SOURCE_DIR}/tests/component/cyclonedds-loopback.xml")
add_test(NAME nmea_client.gpsd
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/clients/gpsd_test.sh $<TARGET_FILE:gyrocompass>
          ${nmea_client_dds_xml} ${gpsd_domain})
set_tests_properties(nmea_client.gpsd PROPERTIES LABELS "nmea;e2e;clients" TIMEOUT 300
  SKIP_RETURN_CODE 77)
# pynmea2 is a Debian package: the system interpreter, not one earlier on PATH (pyenv).
find_program(GYROCOMPASS_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT GYROCOMPASS_SYSTEM_PYTHON3)
  find_program(GYROCOMPASS_SYSTEM_PYTHON3 python3)
endif()
gyrocompass_test_dependency("${GYROCOMPASS_SYSTEM_PYTHON3}" python3 python3
  "the pynmea2 client test (nmea_client.pynmea2)")
if(GYROCOMPASS_SYSTEM_PYTHON3)
  execute_process(COMMAND ${GYROCOMPASS_SYSTEM_PYTHON3} -c "import pynmea2"
    RESULT_VARIABLE pynmea2_rc OUTPUT_QUIET ERROR_QUIET)
  if(pynmea2_rc EQUAL 0)
    set(pynmea2_found TRUE)
  else()
    set(pynmea2_found FALSE)
  endif()
  gyrocompass_test_dependency(${pynmea2_found} "the Python module pynmea2" python3-nmea2
    "the pynmea2 client test (nmea_client.pynmea2)")
endif()
add_test(NAME nmea_client.pynmea2
  COMMAND ${GYROCOMPASS_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/clients/pynmea2_test.py
          $<TARGET_FILE:gyrocompass> ${nmea_client_dds_xml} ${pynmea2_domain})
set_tests_properties(nmea_client.pynmea2 PROPERTIES LABELS "nmea;e2e;clients" TIMEOUT 300
  SKIP_RETURN_CODE 77)
