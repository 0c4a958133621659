# hal: IMU backends. gyrocompass::hal links only the OS; the simulator (gyrocompass::hal_sim)
# additionally needs GeographicLib/Eigen for its physics; gyrocompass::sources is the URI factory.
#
#   gyrocompass::sources -> gyrocompass::hal_sim -> gyrocompass::hal -> Threads
#                        \------------------------------^   (+ Eigen, GeographicLib for hal_sim)

add_library(gyrocompass_hal
  src/crc32_mpeg2.cpp
  src/csv_file_source.cpp
  src/file_channel.cpp
  src/kvh_decoder.cpp
  src/kvh_format_a.cpp
  src/kvh_stream_source.cpp
  src/option_values.cpp
  src/pacer.cpp
  src/playback_speed.cpp
  src/recording_format.cpp
  src/recording_writers.cpp
  src/rotation_format.cpp
  src/source_uri.cpp
  # device I/O: timing, reconnects, serial, SocketCAN
  src/can_channel.cpp
  src/can_encoding.cpp
  src/can_float_assembler.cpp
  src/can_format_a_decoder.cpp
  src/can_mapping.cpp
  src/can_sequence_reassembler.cpp
  src/can_source.cpp
  src/device_state.cpp
  src/frame_rate_estimator.cpp
  src/kvh_bit.cpp
  src/kvh_device_setup.cpp
  src/live_source_options.cpp
  src/reconnect_backoff.cpp
  src/reconnecting_channel.cpp
  src/rotation_units.cpp
  src/serial_channel.cpp
  src/serial_port.cpp
  src/serial_source.cpp
  src/temperature_units.cpp)
add_library(gyrocompass::hal ALIAS gyrocompass_hal)
target_include_directories(gyrocompass_hal PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(gyrocompass_hal PUBLIC cxx_std_20)
target_link_libraries(gyrocompass_hal PUBLIC gyrocompass::common Threads::Threads)
set_target_properties(gyrocompass_hal PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME hal)
gyrocompass_warnings(gyrocompass_hal)
gyrocompass_check_links(gyrocompass_hal gyrocompass::common Threads::Threads)

add_subdirectory(sim)
add_subdirectory(sources)

# libFuzzer targets (fuzz/): clang only, off by default; scripts/fuzz.sh builds and runs them.
option(GYROCOMPASS_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(GYROCOMPASS_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GYROCOMPASS_BUILD_FUZZERS needs clang (libFuzzer), not "
                        "${CMAKE_CXX_COMPILER_ID}; configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_subdirectory(${PROJECT_SOURCE_DIR}/fuzz ${PROJECT_BINARY_DIR}/fuzz)
endif()
