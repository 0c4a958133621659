gyrocompass_add_gtest(gyrocompass_acceptance_tests
  SOURCES north_seeking_acceptance_test.cpp
  LIBS gyrocompass::sources gyrocompass::estimator GeographicLib::GeographicLib
  LABELS acceptance)
