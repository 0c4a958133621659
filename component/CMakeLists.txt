# component/: one folder per library, each with one purpose and one allowed link set (checked
# at configure time, cmake/GyrocompassLayers.cmake):
#
#   config/   gyrocompass::config     the YAML configuration schema, load_config, validate
#   nmea/     gyrocompass::nmea       NMEA 0183 sentences, sinks and pacing (the OS, and
#                                     gyrocompass::hal's serial port)
#   runtime/  gyrocompass::runtime    DDS-free pieces of the live loop (pacers, stamp clock,
#                                     stop flag, console status, NMEA adapter, HAL->estimator)
#   tools/    gyrocompass::tools      the offline jobs align | calibrate | allan | bearing, one
#                                     read loop (no DDS)
#   .         gyrocompass::component  the only Cyclone DDS user: RAII wrappers, QoS, topic
#                                     conversions, the Component sample loop, DDS inputs
#   app/      gyrocompass             the executable (composition root, the only CLI11 user)

add_subdirectory(config)
add_subdirectory(nmea)
add_subdirectory(runtime)
add_subdirectory(tools)

add_library(gyrocompass_component STATIC
  src/dds/entity.cpp
  src/dds/error.cpp
  src/dds/participant.cpp
  src/dds/qos.cpp
  src/aiding_input.cpp
  src/alignment_control.cpp
  src/aiding_validation.cpp
  src/alignment_state.cpp
  src/attitude_message.cpp
  src/calibration_message.cpp
  src/calibration_writer.cpp
  src/input_controller.cpp
  src/input_health.cpp
  src/input_subscriber.cpp
  src/input_validation.cpp
  src/component.cpp
  src/health_message.cpp
  src/heading_message.cpp
  src/idl_time.cpp
  src/imu_measurement.cpp
  src/message_json.cpp
  src/message_table.cpp
  src/monitor.cpp
  src/navigation_message.cpp
  src/publisher.cpp
  src/topic_qos.cpp
  src/dds_security.cpp
  src/ros2_imu_message.cpp
  src/ros2_mirror.cpp
  src/ros2_odometry_message.cpp
  src/writer_status.cpp
  src/dds_profile.cpp
  "${CMAKE_CURRENT_BINARY_DIR}/tether_profile_xml.cpp")
add_library(gyrocompass::component ALIAS gyrocompass_component)
# The shipped tether profile, embedded for `run --tether` (dds_profile.hpp).
set(GYROCOMPASS_TETHER_XML_FILE "${PROJECT_SOURCE_DIR}/packaging/cyclonedds-tether.xml")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${GYROCOMPASS_TETHER_XML_FILE}")
file(READ "${GYROCOMPASS_TETHER_XML_FILE}" GYROCOMPASS_TETHER_XML)
configure_file(src/tether_profile_xml.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/tether_profile_xml.cpp"
  @ONLY)
target_include_directories(gyrocompass_component PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(gyrocompass_component
  PUBLIC
    gyrocompass::idl
    CycloneDDS::ddsc
    gyrocompass::common
    gyrocompass::config
    gyrocompass::estimator
    gyrocompass::hal
    gyrocompass::runtime
    Eigen3::Eigen
    nlohmann_json::nlohmann_json
  PRIVATE
    spdlog::spdlog)
gyrocompass_warnings(gyrocompass_component)

gyrocompass_check_links(gyrocompass_component gyrocompass::idl CycloneDDS::ddsc
  gyrocompass::common gyrocompass::config gyrocompass::estimator gyrocompass::hal
  gyrocompass::runtime Eigen3::Eigen nlohmann_json::nlohmann_json spdlog::spdlog)

add_subdirectory(app)
