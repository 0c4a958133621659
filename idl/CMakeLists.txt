# idl: topic types, generated with idlc_generate into C (gyrocompass.h / gyrocompass.c).
#
# - Every struct is @final in the IDL itself, so no extensibility warning is silenced here.
# - NO_TYPE_INFO: endpoints match by type name (safest across DDS vendors) and each endpoint
#   announcement shrinks from ~450 B to ~160 B, which matters on a slow tether.
# - The generated code is compiled into the static library gyrocompass_idl without the project
#   warning set (it is not our code). It needs the Cyclone headers to compile; the library itself
#   is linked only by gyrocompass::component, the one target that links CycloneDDS::ddsc.
idlc_generate(TARGET gyrocompass_idl_generated
  FILES "${CMAKE_CURRENT_SOURCE_DIR}/gyrocompass.idl"
  NO_TYPE_INFO)

add_library(gyrocompass_idl STATIC)
add_library(gyrocompass::idl ALIAS gyrocompass_idl)
target_link_libraries(gyrocompass_idl PRIVATE gyrocompass_idl_generated)
target_include_directories(gyrocompass_idl
  PUBLIC
    "${CMAKE_CURRENT_BINARY_DIR}"
    "$<TARGET_PROPERTY:CycloneDDS::ddsc,INTERFACE_INCLUDE_DIRECTORIES>")
set_target_properties(gyrocompass_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
gyrocompass_check_links(gyrocompass_idl gyrocompass_idl_generated gyrocompass_ros2_idl_generated)

# ROS 2 message types of the optional ROS 2 mirror (idl/ros2/ros2_messages.idl, rmw naming:
# pkg::msg::dds_::Type_), generated like the topic types, without type information.
idlc_generate(TARGET gyrocompass_ros2_idl_generated
  FILES "${CMAKE_CURRENT_SOURCE_DIR}/ros2/ros2_messages.idl"
  NO_TYPE_INFO)
target_link_libraries(gyrocompass_idl PRIVATE gyrocompass_ros2_idl_generated)
