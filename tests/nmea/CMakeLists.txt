# NMEA 0183 output: sentence formatting against an independent parser, destinations, sinks
# (UDP loopback, pty), the output policy.
gyrocompass_add_gtest(nmea_test
  SOURCES sentences_test.cpp destination_test.cpp sinks_test.cpp output_test.cpp
  LIBS gyrocompass::nmea
  LABELS nmea)
target_include_directories(nmea_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

