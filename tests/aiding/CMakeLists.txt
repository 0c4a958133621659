# Aiding data offline (issue 12 item 4): the DVL / depth CSV readers and their merge into a
# replay (in process), and `gyrocompass align --velocity --depth --navigation` on a simulated
# survey against the simulator's truth (child processes).
gyrocompass_add_gtest(gyrocompass_aiding_csv_tests
  SOURCES aiding_csv_test.cpp
  LIBS gyrocompass::tools gyrocompass_component_test_support
  LABELS aiding)

gyrocompass_add_gtest(gyrocompass_align_aiding_tests
  SOURCES align_aiding_cli_test.cpp
  LIBS gyrocompass_component_test_support nlohmann_json::nlohmann_json
  LABELS "aiding;cli"
  PROPERTIES TIMEOUT 300)
target_compile_definitions(gyrocompass_align_aiding_tests PRIVATE
  GYROCOMPASS_EXE="$<TARGET_FILE:gyrocompass>")
add_dependencies(gyrocompass_align_aiding_tests gyrocompass)
