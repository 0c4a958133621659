# Faults (issue 15 item 5): atomic file writes with a kill -9 test, and a foreign writer
# flooding the Command and Position inputs of `gyrocompass run` (DDS domain 224).
gyrocompass_add_gtest(gyrocompass_atomic_file_tests
  SOURCES atomic_file_test.cpp
  LIBS gyrocompass::tools gyrocompass::common
  LABELS faults)

add_executable(gyrocompass_input_flood input_flood.cpp)
target_link_libraries(gyrocompass_input_flood PRIVATE gyrocompass::component)
gyrocompass_warnings(gyrocompass_input_flood)

add_test(NAME gyrocompass_input_flood
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/input_flood_test.sh $<TARGET_FILE:gyrocompass>
          $<TARGET_FILE:gyrocompass_input_flood> ${PROJECT_SOURCE_DIR}/tests/component/cyclonedds-loopback.xml)
set_tests_properties(gyrocompass_input_flood PROPERTIES LABELS "faults;e2e" TIMEOUT 300)
