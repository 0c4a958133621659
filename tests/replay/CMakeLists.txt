# Golden replay: a recording simulated at test time from a fixed seed goes through
# `gyrocompass align` (--json and text, pinned to --method triad); the output is compared field by
# field with expected_align.json (tolerances in replay_test.cpp) and line by line with
# expected_align.txt; `align --method filter --json` with expected_align_filter.json.
# `run` of the same recording with `echo` readers of Heading and Attitude: expected_run_echo.json
# (one sample per second of device time, the wall-clock stamp left out).
# A 12-pose recording goes through `calibrate --json` (expected_calibrate.json, same tolerances).
# Any behaviour change of the decoder, the aligner, the static detector, the calibration or the
# reports shows as a named difference.
#
# After an intended change, regenerate the expected files and review its diff:
#   GYROCOMPASS_REPLAY_UPDATE=1 ctest --test-dir build -R replay
gyrocompass_add_gtest(gyrocompass_replay_tests
  SOURCES replay_test.cpp
  LIBS gyrocompass_component_test_support nlohmann_json::nlohmann_json
  LABELS "replay;cli")
target_compile_definitions(gyrocompass_replay_tests PRIVATE
  GYROCOMPASS_EXE="$<TARGET_FILE:gyrocompass>"
  GYROCOMPASS_REPLAY_EXPECTED="${CMAKE_CURRENT_SOURCE_DIR}/expected_align.json"
  GYROCOMPASS_REPLAY_EXPECTED_TEXT="${CMAKE_CURRENT_SOURCE_DIR}/expected_align.txt"
  GYROCOMPASS_REPLAY_EXPECTED_FILTER="${CMAKE_CURRENT_SOURCE_DIR}/expected_align_filter.json"
  GYROCOMPASS_REPLAY_EXPECTED_CALIBRATE="${CMAKE_CURRENT_SOURCE_DIR}/expected_calibrate.json"
  GYROCOMPASS_REPLAY_EXPECTED_RUN_ECHO="${CMAKE_CURRENT_SOURCE_DIR}/expected_run_echo.json")
add_dependencies(gyrocompass_replay_tests gyrocompass)
