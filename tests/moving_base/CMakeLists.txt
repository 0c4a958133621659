# The moving-base alignment on hal::sim trajectories: acceptance scenarios with few seeds as
# tests, and the Monte Carlo report (scripts/accuracy.sh) with 50 seeds.
add_executable(gyrocompass_moving_base_report report.cpp)
target_link_libraries(gyrocompass_moving_base_report PRIVATE gyrocompass::estimator
  gyrocompass::hal_sim)
gyrocompass_warnings(gyrocompass_moving_base_report)
