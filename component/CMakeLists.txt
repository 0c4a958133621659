# component: the only layer that links Cyclone DDS; also the gyrocompass executable.
#
#   gyrocompass::component  DDS RAII wrappers, topic conversions, the Component sample loop,
#                           offline alignment (library, links CycloneDDS::ddsc)
#   gyrocompass             the executable: run | align | echo | simulate | calibrate | allan |
#                           bearing (component/app)

foreach(dir config tools)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()

add_library(gyrocompass_component STATIC
  src/dds/entity.cpp
  src/dds/error.cpp
  src/dds/participant.cpp
  src/dds/qos.cpp
  src/alignment_report.cpp
  src/alignment_state.cpp
  src/attitude_message.cpp
  src/calibration_message.cpp
  src/calibration_writer.cpp
  src/input_controller.cpp
  src/input_health.cpp
  src/input_subscriber.cpp
  src/input_validation.cpp
  src/component.cpp
  src/console_status.cpp
  src/device_time_pacer.cpp
  src/health_message.cpp
  src/heading_message.cpp
  src/idl_time.cpp
  src/imu_measurement.cpp
  src/message_json.cpp
  src/nmea_output.cpp
  src/offline_alignment.cpp
  src/publisher.cpp
  src/rate_meter.cpp
  src/signal_stopper.cpp
  src/stale_filter.cpp
  src/stamp_clock.cpp
  src/topic_qos.cpp
  src/dds_security.cpp
  src/ros2_imu_message.cpp
  src/ros2_mirror.cpp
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
    gyrocompass::config
    gyrocompass::estimator
    gyrocompass::hal
    gyrocompass::nmea
    Eigen3::Eigen
    nlohmann_json::nlohmann_json
  PRIVATE
    spdlog::spdlog)
gyrocompass_warnings(gyrocompass_component)

add_executable(gyrocompass
  app/main.cpp
  app/align_command.cpp
  app/echo_command.cpp
  app/run_command.cpp
  app/simulate_command.cpp
  app/overrides.cpp
  app/calibration_option.cpp
  app/calibrate_command.cpp
  app/allan_command.cpp
  app/bearing_command.cpp
  app/send_command.cpp)
target_link_libraries(gyrocompass PRIVATE
  gyrocompass::component
  gyrocompass::tools
  gyrocompass::sources
  gyrocompass::hal_sim
  CLI11::CLI11
  spdlog::spdlog)
gyrocompass_warnings(gyrocompass)

include(GNUInstallDirs)
install(TARGETS gyrocompass RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
