# Multi-position calibration: simulated campaigns (hal_sim) through the static detector and the
# bias calibration (estimator).
gyrocompass_add_gtest(gyrocompass_calibration_tests
  SOURCES
    sim_multi_pose_test.cpp
    static_detector_test.cpp
    bias_calibration_test.cpp
    calibration_acceptance_test.cpp
    calibration_campaign_test.cpp
  LIBS gyrocompass::estimator gyrocompass::runtime gyrocompass::hal_sim GeographicLib::GeographicLib
  LABELS calibration)
target_include_directories(gyrocompass_calibration_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
