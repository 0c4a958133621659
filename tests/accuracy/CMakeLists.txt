# The field tools (gyrocompass::tools) on simulated data: calibration file round trip, calibration
# and Allan runs through the byte path, the bearing campaign against GeographicLib azimuths.
gyrocompass_add_gtest(gyrocompass_tools_tests
  SOURCES
    calibration_file_test.cpp
    calibration_run_test.cpp
    allan_run_test.cpp
    bearing_campaign_test.cpp
  LIBS gyrocompass::tools gyrocompass::runtime gyrocompass::sources gyrocompass::hal_sim GeographicLib::GeographicLib
  LABELS accuracy)
target_include_directories(gyrocompass_tools_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/tests/calibration)
target_compile_definitions(gyrocompass_tools_tests PRIVATE
  GYROCOMPASS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# AllanRun plots with gnuplot (and skips without it).
gyrocompass_test_program(gnuplot gnuplot-nox "the Allan plot test")

# The reproduction of the paper's Fig. 3 and Table I (scripts/accuracy.sh); not a test.
add_executable(gyrocompass_accuracy_report accuracy_report.cpp)
target_link_libraries(gyrocompass_accuracy_report PRIVATE gyrocompass::tools gyrocompass::runtime gyrocompass::sources
  gyrocompass::hal_sim GeographicLib::GeographicLib)
gyrocompass_warnings(gyrocompass_accuracy_report)

# The command line end to end (needs the gyrocompass executable with the tool commands).
add_test(NAME gyrocompass_cli_calibration_workflow
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_workflow.sh $<TARGET_FILE:gyrocompass>
          ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(gyrocompass_cli_calibration_workflow PROPERTIES LABELS "accuracy;cli"
  TIMEOUT 300)
# Refusals: the exit code (2 usage, 1 runtime error) and the message are both checked.
set(expect_exit bash "${PROJECT_SOURCE_DIR}/tests/expect_exit.sh")
add_test(NAME gyrocompass_cli_calibrate_needs_source
  COMMAND ${expect_exit} 2 "--source is required" $<TARGET_FILE:gyrocompass> calibrate)
set_tests_properties(gyrocompass_cli_calibrate_needs_source PROPERTIES LABELS "accuracy;cli")
add_test(NAME gyrocompass_cli_bearing_bad_point
  COMMAND ${expect_exit} 1 "observer \\(95, 8\\) deg: latitude must be in \\[-90, 90\\]"
    $<TARGET_FILE:gyrocompass> bearing azimuth --observer 95,8 --landmark 49,8)
set_tests_properties(gyrocompass_cli_bearing_bad_point PROPERTIES LABELS "accuracy;cli")
