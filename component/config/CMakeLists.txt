# gyrocompass::config: the YAML configuration loader. One schema table (src/schema_table.cpp)
# drives parsing, validation, default_config_yaml() and the table in docs/configuration.md.
add_library(gyrocompass_config
  src/config.cpp
  src/schema.cpp
  src/schema_table.cpp)
add_library(gyrocompass::config ALIAS gyrocompass_config)
target_include_directories(gyrocompass_config PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(gyrocompass_config
  PUBLIC gyrocompass::estimator
  PRIVATE yaml-cpp)
target_compile_features(gyrocompass_config PUBLIC cxx_std_20)
gyrocompass_warnings(gyrocompass_config)
