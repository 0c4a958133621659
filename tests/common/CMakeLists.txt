# gyrocompass::common, the header-only helpers: linked alone, so a test can only use what common
# exports.
gyrocompass_add_gtest(gyrocompass_common_tests
  SOURCES uri_test.cpp angle_wrap_test.cpp
  LIBS gyrocompass::common
  LABELS common)
