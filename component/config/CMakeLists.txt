# gyrocompass::config: the YAML configuration loader. One schema table (src/schema_table.cpp)
# drives parsing, validation, default_config_yaml() and the table in docs/configuration.md.
# yaml-cpp is PRIVATE (no yaml-cpp type in the API); the estimator is PUBLIC (AlignerConfig).
add_library(gyrocompass_config STATIC
  src/config.cpp
  src/schema.cpp
  src/schema_table.cpp)
add_library(gyrocompass::config ALIAS gyrocompass_config)

target_include_directories(gyrocompass_config
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
target_link_libraries(gyrocompass_config
  PUBLIC gyrocompass::estimator
  PRIVATE gyrocompass::common yaml-cpp)
target_compile_features(gyrocompass_config PUBLIC cxx_std_20)
set_target_properties(gyrocompass_config PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  EXPORT_NAME config)
gyrocompass_warnings(gyrocompass_config)
gyrocompass_check_links(gyrocompass_config gyrocompass::estimator gyrocompass::common yaml-cpp)

include(GNUInstallDirs)
install(TARGETS gyrocompass_config
  EXPORT gyrocompassTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES gyrocompass.example.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/gyrocompass)
