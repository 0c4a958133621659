# Estimator specifications: simulated static scenarios with independent truth (no hal layer).
gyrocompass_add_gtest(gyrocompass_estimator_tests
  SOURCES
    test_earth_model.cpp
    test_noise_and_uncertainty.cpp
    test_triad.cpp
    test_static_aligner.cpp
    test_aligner_timing.cpp
    test_heading_sigma.cpp
    test_allan.cpp
    test_bearing.cpp
    test_ros_frames.cpp
    alloc_counter.cpp
  LIBS gyrocompass::estimator GeographicLib::GeographicLib
  LABELS estimator)
target_include_directories(gyrocompass_estimator_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
