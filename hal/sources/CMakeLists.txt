# gyrocompass::sources: open_source(uri), the one place that knows every backend.
add_library(gyrocompass_sources src/open_source.cpp)
add_library(gyrocompass::sources ALIAS gyrocompass_sources)
target_include_directories(gyrocompass_sources PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(gyrocompass_sources PUBLIC gyrocompass::hal gyrocompass::hal_sim)
set_target_properties(gyrocompass_sources PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME sources)
gyrocompass_warnings(gyrocompass_sources)
gyrocompass_check_links(gyrocompass_sources
  gyrocompass::hal gyrocompass::hal_sim)
