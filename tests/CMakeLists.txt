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
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}" ${ARG_PROPERTIES})
endfunction()

foreach(dir hal estimator moving_base component acceptance calibration accuracy bench install nmea interop tether
    security replay)
  add_subdirectory(${dir})
endforeach()
