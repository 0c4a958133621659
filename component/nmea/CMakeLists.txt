# gyrocompass::nmea: NMEA 0183 output. Sentence formatting and checksums (pure), the output
# schedule (device-time pacing, the not-aligned policy) and the sinks: UDP on the OS, serial
# through gyrocompass::hal's SerialPort (the one termios port). No DDS, no estimator types: the
# component maps its solution onto nmea::Fix.
add_library(gyrocompass_nmea STATIC
  src/sentences.cpp
  src/destination.cpp
  src/sinks.cpp
  src/output.cpp)
add_library(gyrocompass::nmea ALIAS gyrocompass_nmea)
target_include_directories(gyrocompass_nmea PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(gyrocompass_nmea PUBLIC cxx_std_20)
set_target_properties(gyrocompass_nmea PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME nmea)
target_link_libraries(gyrocompass_nmea PUBLIC gyrocompass::common gyrocompass::hal)
gyrocompass_warnings(gyrocompass_nmea)
gyrocompass_check_links(gyrocompass_nmea gyrocompass::common gyrocompass::hal)
