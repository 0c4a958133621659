# libFuzzer targets (clang only; enabled with -DGYROCOMPASS_BUILD_FUZZERS=ON, see
# scripts/fuzz.sh). Each target links gyrocompass::hal; build the whole tree with
# -fsanitize=fuzzer-no-link,address,undefined so that the library is instrumented too.
foreach(target kvh_decoder can_reassembly source_uri csv_source)
  add_executable(gyrocompass_fuzz_${target} ${target}_fuzz.cpp)
  target_link_libraries(gyrocompass_fuzz_${target} PRIVATE gyrocompass::hal)
  target_compile_options(gyrocompass_fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(gyrocompass_fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  gyrocompass_warnings(gyrocompass_fuzz_${target})
endforeach()
