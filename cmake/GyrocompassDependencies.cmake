# All third-party dependencies, found once. Every one is a Debian 12 package installed by
# scripts/setup.sh; the message names the package when one is missing.

macro(gyrocompass_require pkg debian)
  find_package(${pkg} ${ARGN})
  if(NOT ${pkg}_FOUND)
    message(FATAL_ERROR "gyrocompass: ${pkg} not found; install Debian package '${debian}' (scripts/setup.sh does)")
  endif()
endmacro()

gyrocompass_require(Eigen3 libeigen3-dev 3.4 NO_MODULE)
gyrocompass_require(CycloneDDS cyclonedds-dev 0.10)
gyrocompass_require(CLI11 libcli11-dev CONFIG)
gyrocompass_require(yaml-cpp libyaml-cpp-dev)
gyrocompass_require(spdlog libspdlog-dev)
gyrocompass_require(nlohmann_json nlohmann-json3-dev 3)

# GeographicLib 2.1 on Debian ships only a Find module: GyrocompassGeographicLib.cmake wraps it in
# the imported target GeographicLib::GeographicLib (also installed for find_package(gyrocompass)).
include(GyrocompassGeographicLib)
gyrocompass_find_geographiclib()
if(NOT GeographicLib_FOUND)
  message(FATAL_ERROR "gyrocompass: GeographicLib not found; install Debian package 'libgeographiclib-dev' (scripts/setup.sh does)")
endif()

find_package(Threads REQUIRED)
