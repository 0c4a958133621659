# Benchmarks: run by hand or scripts/bench.sh, figures go to docs/performance.md. Not a ctest
# entry: speed is measured here, never asserted in a unit test.
add_executable(gyrocompass_bench decode_estimate_benchmark.cpp)
target_link_libraries(gyrocompass_bench PRIVATE gyrocompass::sources gyrocompass::hal_sim
  gyrocompass::estimator benchmark::benchmark)
gyrocompass_warnings(gyrocompass_bench)
