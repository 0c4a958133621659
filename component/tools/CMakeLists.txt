# gyrocompass::tools: the field tools behind `gyrocompass calibrate | allan | bearing` (no DDS):
# a recording through the static detector and the bias calibration, the Allan deviation with
# its plot, the landmark-bearing campaign; the YAML calibration file that `align` and `run` read.
add_library(gyrocompass_tools STATIC
  src/allan_run.cpp
  src/bearing_campaign.cpp
  src/calibration_file.cpp
  src/calibration_run.cpp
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
    gyrocompass::sources
    gyrocompass::hal_sim
    yaml-cpp)
gyrocompass_warnings(gyrocompass_tools)
