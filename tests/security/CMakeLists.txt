# DDS Security test (label "security"): scripts/make-security.sh makes a test PKI; a secured
# `gyrocompass run` publishes, an authenticated reader in the test receives Heading, an
# unauthenticated `gyrocompass echo` receives nothing. DDS domain 182.
# Needs Cyclone's security plugins (libddsc0debian ships them) and openssl; without them
# configuring fails with GYROCOMPASS_REQUIRE_ALL=ON (CI), or the test is registered anyway and
# reports itself SKIPPED.

find_library(GYROCOMPASS_DDS_SECURITY_AUTH_LIBRARY NAMES dds_security_auth
  PATH_SUFFIXES libddsc0debian)
find_program(GYROCOMPASS_OPENSSL openssl)

gyrocompass_test_dependency("${GYROCOMPASS_DDS_SECURITY_AUTH_LIBRARY}"
  "Cyclone DDS security plugin (libdds_security_auth)" libddsc0debian "the DDS Security test")
gyrocompass_test_dependency("${GYROCOMPASS_OPENSSL}" "openssl" openssl "the DDS Security test")
if(NOT GYROCOMPASS_DDS_SECURITY_AUTH_LIBRARY OR NOT GYROCOMPASS_OPENSSL)
  add_test(NAME DdsSecurity.Skipped
    COMMAND ${CMAKE_COMMAND} -E echo
      "SKIPPED: Cyclone DDS security plugin (libdds_security_auth) or openssl not installed")
  set_tests_properties(DdsSecurity.Skipped PROPERTIES
    SKIP_REGULAR_EXPRESSION "SKIPPED:" LABELS "security")
  return()
endif()

gyrocompass_add_gtest(gyrocompass_security_tests
  SOURCES security_test.cpp
  LIBS gyrocompass::component gyrocompass_component_test_support
  LABELS security)
target_compile_definitions(gyrocompass_security_tests PRIVATE
  GYROCOMPASS_EXE="$<TARGET_FILE:gyrocompass>"
  GYROCOMPASS_MAKE_SECURITY="${PROJECT_SOURCE_DIR}/scripts/make-security.sh")
add_dependencies(gyrocompass_security_tests gyrocompass)
