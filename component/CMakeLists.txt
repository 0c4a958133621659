# component: the only layer that links Cyclone DDS; also the gyrocompass executable.
#
#   gyrocompass::component  DDS RAII wrappers, topic conversions, the Component sample loop,
#                           offline alignment (library, links CycloneDDS::ddsc)

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/config/CMakeLists.txt")
  add_subdirectory(config)
endif()

add_library(gyrocompass_component STATIC
  src/dds/entity.cpp
  src/dds/error.cpp
  src/dds/participant.cpp
  src/dds/qos.cpp
  src/topic_qos.cpp)
add_library(gyrocompass::component ALIAS gyrocompass_component)
target_include_directories(gyrocompass_component PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(gyrocompass_component
  PUBLIC
    gyrocompass::idl
    CycloneDDS::ddsc)
gyrocompass_warnings(gyrocompass_component)
