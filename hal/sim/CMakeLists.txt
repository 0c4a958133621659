# gyrocompass::hal_sim: a static, multi-pose or moving-base (Trajectory) KVH 1750 on the WGS84 earth, emitting Format A
# bytes (SimChannel) or, without the byte path, samples (SimSampleSource).
add_library(gyrocompass_hal_sim
  src/aiding_yaml.cpp
  src/depth_simulator.cpp
  src/dvl_simulator.cpp
  src/increment_generator.cpp
  src/increments_csv.cpp
  src/local_earth.cpp
  src/sim_channel.cpp
  src/sim_config.cpp
  src/sim_frame_generator.cpp
  src/sim_options.cpp
  src/pose_schedule.cpp
  src/sim_pose.cpp
  src/sim_sample_source.cpp
  src/sim_source.cpp
  src/sim_truth.cpp
  src/trajectory.cpp
  src/trajectory_model.cpp
  src/trajectory_options.cpp
  src/trajectory_yaml.cpp
  src/truth_csv.cpp
  src/write_simulation.cpp)
add_library(gyrocompass::hal_sim ALIAS gyrocompass_hal_sim)
target_include_directories(gyrocompass_hal_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# Eigen is public (SimTruth holds Eigen types); GeographicLib stays an implementation detail.
target_link_libraries(gyrocompass_hal_sim
  PUBLIC gyrocompass::hal Eigen3::Eigen
  PRIVATE GeographicLib::GeographicLib
  # yaml-cpp: sim://?trajectory=FILE and simulate --trajectory read a YAML trajectory here.
          yaml-cpp)
set_target_properties(gyrocompass_hal_sim PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME hal_sim)
gyrocompass_warnings(gyrocompass_hal_sim)
gyrocompass_check_links(gyrocompass_hal_sim
  gyrocompass::hal Eigen3::Eigen GeographicLib::GeographicLib
  yaml-cpp "$<LINK_ONLY:GeographicLib::GeographicLib>" "$<LINK_ONLY:yaml-cpp>")
