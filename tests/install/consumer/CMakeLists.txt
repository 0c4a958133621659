# A project outside the gyrocompass tree: uses only the installed package.
cmake_minimum_required(VERSION 3.22)
project(gyrocompass_consumer LANGUAGES C CXX)

find_package(gyrocompass 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE gyrocompass::estimator gyrocompass::nmea)

# Topic types from the installed IDL, generated with Cyclone's idlc (when Cyclone is there).
find_package(CycloneDDS QUIET)
if(CycloneDDS_FOUND)
  idlc_generate(TARGET consumer_types FILES ${gyrocompass_IDL_FILES} NO_TYPE_INFO)
  target_link_libraries(consumer PRIVATE consumer_types)
  target_compile_definitions(consumer PRIVATE CONSUMER_HAS_TOPIC_TYPES=1)
endif()
