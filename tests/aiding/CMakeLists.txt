# Aiding data offline (issue 12 item 4): the DVL / depth CSV readers and their merge into a
# replay (in process).
gyrocompass_add_gtest(gyrocompass_aiding_csv_tests
  SOURCES aiding_csv_test.cpp
  LIBS gyrocompass::tools gyrocompass_component_test_support
  LABELS aiding)
