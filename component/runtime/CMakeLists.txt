# gyrocompass::runtime: the DDS-free building blocks of the live loop and the offline jobs:
# the HAL sample -> estimator measurement conversion, stop flag and SIGINT/SIGTERM stopper,
# device-time pacing, the stamp clock, the rate meter, the stale filter, the console status line
# and the NMEA output adapter (solution -> nmea::Fix). No DDS: the component, the tools and the
# executable all link it.
add_library(gyrocompass_runtime STATIC
  src/console_status.cpp
  src/device_time_pacer.cpp
  src/imu_measurement.cpp
  src/nmea_output.cpp
  src/rate_meter.cpp
  src/signal_stopper.cpp
  src/stale_filter.cpp
  src/stamp_clock.cpp)
add_library(gyrocompass::runtime ALIAS gyrocompass_runtime)
target_include_directories(gyrocompass_runtime PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(gyrocompass_runtime
  PUBLIC
    gyrocompass::common
    gyrocompass::config
    gyrocompass::estimator
    gyrocompass::hal
    gyrocompass::nmea
  PRIVATE
    spdlog::spdlog)
gyrocompass_warnings(gyrocompass_runtime)
gyrocompass_check_links(gyrocompass_runtime gyrocompass::common gyrocompass::config
  gyrocompass::estimator gyrocompass::hal gyrocompass::nmea spdlog::spdlog)
