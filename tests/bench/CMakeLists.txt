# Benchmarks: run by hand or scripts/bench.sh, figures go to docs/performance.md. Not a ctest
# entry: speed is measured here, never asserted in a unit test.
add_executable(gyrocompass_bench decode_estimate_benchmark.cpp filter_benchmark.cpp)
target_link_libraries(gyrocompass_bench PRIVATE gyrocompass::sources gyrocompass::hal_sim
  gyrocompass::estimator benchmark::benchmark)
gyrocompass_warnings(gyrocompass_bench)

# Allan deviation of a 3-hour 1 kHz recording: time and memory (its own process, so that the
# peak RSS it reports is the Allan path's).
add_executable(gyrocompass_allan_bench allan_benchmark.cpp)
target_link_libraries(gyrocompass_allan_bench PRIVATE gyrocompass::tools gyrocompass::hal_sim
  gyrocompass::estimator benchmark::benchmark)
gyrocompass_warnings(gyrocompass_allan_bench)

# Data age at a reader of `gyrocompass run` (receive time - stamp): scripts/bench-data-age.sh,
# beside ddsperf's one-way latency in the same run.
add_executable(gyrocompass_data_age data_age_reader.cpp)
target_link_libraries(gyrocompass_data_age PRIVATE gyrocompass::component gyrocompass::runtime)
gyrocompass_warnings(gyrocompass_data_age)
