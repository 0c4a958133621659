# gyrocompass::config tests. The generated-file checks compare the committed example config and
# the schema table in docs/configuration.md with what the library generates (set
# GYROCOMPASS_UPDATE_GENERATED=1 when running the test to rewrite both).
gyrocompass_add_gtest(gyrocompass_config_test
  SOURCES config_test.cpp
  LIBS gyrocompass::config
  LABELS config)
get_filename_component(gyrocompass_config_root "${CMAKE_CURRENT_SOURCE_DIR}/../../.." ABSOLUTE)
target_compile_definitions(gyrocompass_config_test PRIVATE
  GYROCOMPASS_EXAMPLE_CONFIG="${gyrocompass_config_root}/component/config/gyrocompass.example.yaml"
  GYROCOMPASS_CONFIGURATION_DOC="${gyrocompass_config_root}/docs/configuration.md")
