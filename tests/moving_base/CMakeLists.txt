# The moving-base alignment on hal::sim trajectories: acceptance scenarios with few seeds as
# tests, and the Monte Carlo report (scripts/accuracy.sh) with 50 seeds.
add_executable(gyrocompass_moving_base_report report.cpp)
target_link_libraries(gyrocompass_moving_base_report PRIVATE gyrocompass::estimator
  gyrocompass::hal_sim)
gyrocompass_warnings(gyrocompass_moving_base_report)

gyrocompass_add_gtest(gyrocompass_moving_base_tests
  SOURCES strapdown_test.cpp filter_aligner_test.cpp north_finding_test.cpp navigation_test.cpp
    realised_floor_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/estimator/alloc_counter.cpp
  LIBS gyrocompass::estimator gyrocompass::hal_sim
  LABELS "estimator;moving_base")
target_include_directories(gyrocompass_moving_base_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/tests/estimator)
