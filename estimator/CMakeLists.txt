# estimator: calibration and north seeking, one sub-folder per job (include/gyrocompass/estimator/
# and src/): alignment/ (static aligner, block accumulator, TRIAD, uncertainty), calibration/,
# allan/, bearing/; earth_model, noise_model, ros_frames and measurement at the top. It links only Eigen (PUBLIC, it is in the API), gyrocompass::common
# (header-only) and GeographicLib (PRIVATE, an implementation detail of EarthModel). No I/O, no DDS, no logging.
add_library(gyrocompass_estimator STATIC
  src/earth_model.cpp
  src/noise_model.cpp
  src/alignment/alignment_state.cpp
  src/alignment/block_accumulator.cpp
  src/alignment/heading_uncertainty.cpp
  src/alignment/static_aligner.cpp
  src/alignment/triad.cpp
  src/alignment/strapdown.cpp
  src/alignment/inertial_coarse.cpp
  src/alignment/error_state_filter.cpp
  src/alignment/filter_aligner.cpp
  src/alignment/aligner.cpp
  src/alignment/north_finding.cpp
  src/calibration/static_detector.cpp
  src/calibration/bias_calibration.cpp
  src/calibration/calibration_campaign.cpp
  src/allan/allan_accumulator.cpp
  src/allan/noise_readout.cpp
  src/bearing/bearing.cpp
  src/ros_frames.cpp)
add_library(gyrocompass::estimator ALIAS gyrocompass_estimator)

target_include_directories(gyrocompass_estimator
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
target_link_libraries(gyrocompass_estimator
  PUBLIC Eigen3::Eigen gyrocompass::common
  PRIVATE GeographicLib::GeographicLib)
target_compile_features(gyrocompass_estimator PUBLIC cxx_std_20)
set_target_properties(gyrocompass_estimator PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  EXPORT_NAME estimator)
gyrocompass_warnings(gyrocompass_estimator)
gyrocompass_check_links(gyrocompass_estimator Eigen3::Eigen gyrocompass::common
  GeographicLib::GeographicLib)

include(GNUInstallDirs)
install(TARGETS gyrocompass_estimator
  EXPORT gyrocompassTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
