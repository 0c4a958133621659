find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)
include(GyrocompassTestDependencies)

# gyrocompass_add_gtest(<name> SOURCES ... LIBS ... [LABELS ...])
# One GoogleTest executable; every TEST becomes its own ctest entry.
function(gyrocompass_add_gtest name)
  # PROPERTIES: further ctest properties of every discovered test, as name value pairs.
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  gyrocompass_warnings(${name})
  # The labels are set by a file ctest reads after the discovered tests: gtest_discover_tests
  # splits a list-valued property at its ';' (LABELS "hal;io" became LABELS hal and a stray
  # "io"), so every test of a binary had only its first label and `ctest -L io` ran none.
  set(properties)
  if(ARG_PROPERTIES)
    set(properties PROPERTIES ${ARG_PROPERTIES})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_LIST ${name}_TESTS ${properties})
  if(ARG_LABELS)
    set(labels_file "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
    file(WRITE "${labels_file}"
      "if(DEFINED ${name}_TESTS)\n"
      "  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\")\n"
      "endif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels_file}")
  endif()
endfunction()

# gyrocompass_test_domain(<var> <name>): the DDS domain id k<name> of the one list,
# tests/component/support/dds_domains.hpp, for tests driven by scripts.
function(gyrocompass_test_domain var name)
  file(STRINGS "${PROJECT_SOURCE_DIR}/tests/component/support/dds_domains.hpp" line
    REGEX "std::uint32_t k${name} = [0-9]+;")
  if(NOT line MATCHES "= ([0-9]+)")
    message(FATAL_ERROR "no DDS domain k${name} in tests/component/support/dds_domains.hpp")
  endif()
  set(${var} ${CMAKE_MATCH_1} PARENT_SCOPE)
endfunction()

foreach(dir common hal estimator moving_base component acceptance calibration accuracy bench install nmea interop tether
    security replay faults soak fuzz aiding)
  add_subdirectory(${dir})
endforeach()
