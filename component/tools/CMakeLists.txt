# gyrocompass::tools: the offline jobs behind `gyrocompass align | calibrate | allan | bearing`
# (no DDS), siblings on one read loop (sample_loop.hpp, read_all): a recording through the
# static aligner and its report, through the static detector and the bias calibration, the
# Allan deviation with its plot, the DVL/depth logs merged into an alignment replay and the
# navigation CSV, the landmark-bearing campaign; the YAML calibration file that
# `align` and `run` read.
add_library(gyrocompass_tools STATIC
  src/aiding_csv.cpp
  src/aiding_replay.cpp
  src/csv_rows.cpp
  src/alignment_plot.cpp
  src/alignment_report.cpp
  src/allan_run.cpp
  src/bearing_campaign.cpp
  src/calibration_file.cpp
  src/calibration_run.cpp
  src/navigation_csv.cpp
  src/offline_alignment.cpp
  src/sample_loop.cpp)
add_library(gyrocompass::tools ALIAS gyrocompass_tools)
target_include_directories(gyrocompass_tools PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(gyrocompass_tools
  PUBLIC
    gyrocompass::estimator
    gyrocompass::config
    gyrocompass::hal
    nlohmann_json::nlohmann_json
  PRIVATE
    gyrocompass::common
    gyrocompass::runtime
    spdlog::spdlog
    gyrocompass::sources
    gyrocompass::hal_sim
    yaml-cpp)
gyrocompass_warnings(gyrocompass_tools)
gyrocompass_check_links(gyrocompass_tools gyrocompass::estimator gyrocompass::config
  gyrocompass::hal nlohmann_json::nlohmann_json gyrocompass::common gyrocompass::runtime
  spdlog::spdlog gyrocompass::sources gyrocompass::hal_sim yaml-cpp)
