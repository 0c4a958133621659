# The fuzz harnesses of fuzz/ as plain executables (fuzz/replay_main.cpp instead of libFuzzer's
# main), run by ctest over their committed seed corpus fuzz/corpus/<target>: the invariants the
# harnesses assert (byte accounting, frame conservation, URI round trip) are regression tests in
# every build, with or without clang. scripts/fuzz.sh still does the fuzzing. Label "fuzz".
foreach(target kvh_decoder can_reassembly source_uri csv_source)
  add_executable(gyrocompass_fuzz_replay_${target}
    ${PROJECT_SOURCE_DIR}/fuzz/${target}_fuzz.cpp ${PROJECT_SOURCE_DIR}/fuzz/replay_main.cpp)
  target_link_libraries(gyrocompass_fuzz_replay_${target} PRIVATE gyrocompass::hal)
  gyrocompass_warnings(gyrocompass_fuzz_replay_${target})
  add_test(NAME fuzz_corpus.${target}
    COMMAND gyrocompass_fuzz_replay_${target} ${PROJECT_SOURCE_DIR}/fuzz/corpus/${target})
  set_tests_properties(fuzz_corpus.${target} PROPERTIES LABELS "fuzz" TIMEOUT 120)
endforeach()
