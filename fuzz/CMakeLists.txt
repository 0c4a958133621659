# libFuzzer targets (clang only; enabled with -DGYROCOMPASS_BUILD_FUZZERS=ON, see
# scripts/fuzz.sh). Build the whole tree with -fsanitize=fuzzer-no-link,address,undefined so
# that the libraries are instrumented too.
function(gyrocompass_add_fuzzer target)
  add_executable(gyrocompass_fuzz_${target} ${target}_fuzz.cpp)
  target_link_libraries(gyrocompass_fuzz_${target} PRIVATE ${ARGN})
  target_compile_options(gyrocompass_fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(gyrocompass_fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  gyrocompass_warnings(gyrocompass_fuzz_${target})
endfunction()

foreach(target kvh_decoder can_reassembly source_uri csv_source)
  gyrocompass_add_fuzzer(${target} gyrocompass::hal)
endforeach()
gyrocompass_add_fuzzer(config_yaml gyrocompass::config)
gyrocompass_add_fuzzer(nmea_destination gyrocompass::nmea)
# These two compile the one source file under test instead of linking its whole library
# (gyrocompass::tools, gyrocompass::component with Cyclone DDS): the fuzz build in CI stays short.
gyrocompass_add_fuzzer(calibration_file gyrocompass::config gyrocompass::estimator
  gyrocompass::common yaml-cpp)
target_sources(gyrocompass_fuzz_calibration_file PRIVATE
  ${PROJECT_SOURCE_DIR}/component/tools/src/calibration_file.cpp)
target_include_directories(gyrocompass_fuzz_calibration_file PRIVATE
  ${PROJECT_SOURCE_DIR}/component/tools/include)
gyrocompass_add_fuzzer(input_validation gyrocompass::idl gyrocompass::estimator spdlog::spdlog)
target_sources(gyrocompass_fuzz_input_validation PRIVATE
  ${PROJECT_SOURCE_DIR}/component/src/input_validation.cpp)
target_include_directories(gyrocompass_fuzz_input_validation PRIVATE
  ${PROJECT_SOURCE_DIR}/component/include)
