cmake_minimum_required(VERSION 3.22)
project(gyrocompass VERSION 0.1.0 DESCRIPTION "North-seeking FOG attitude and heading reference on DDS" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Executables (gyrocompass, tests, benchmarks) land in <build>/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(GYROCOMPASS_BUILD_TESTS "Build the GoogleTest suite and benchmarks" ON)
option(GYROCOMPASS_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GyrocompassWarnings)
include(GyrocompassDependencies)
include(GyrocompassLayers)

add_subdirectory(common)
add_subdirectory(idl)
add_subdirectory(hal)
add_subdirectory(estimator)
add_subdirectory(component)
gyrocompass_check_every_library(common idl hal estimator component)

# cmake --install: binary, libraries, headers, IDL, config, systemd unit, CMake package; CPack.
include(GyrocompassInstall)

if(GYROCOMPASS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
