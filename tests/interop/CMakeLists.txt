# Interoperability tests (label "interop"): a Fast DDS 2.9 subscriber, generated at build time by
# fastddsgen from the project's own IDL (idl/gyrocompass.idl and idl/ros2/ros2_messages.idl),
# receives what `gyrocompass run` (Cyclone DDS) publishes, and writes the inputs it reads; a
# ROS 2-layout reader (ros2/, written from the ROS 2 message definitions) reads the mirror.
# DDS domains 180-181, 188-189 and 230-232 (183: the Cyclone-only ROS 2 mirror test).
# Built only when Fast DDS (Debian libfastrtps-dev) and fastddsgen are installed; otherwise
# configuring fails with GYROCOMPASS_REQUIRE_ALL=ON (CI), or the test is registered anyway and
# reports itself SKIPPED.

# The ROS 2 mirror's conversions and DDS names, with Cyclone only (always built).
gyrocompass_add_gtest(gyrocompass_ros2_mirror_tests
  SOURCES ros2_mirror_test.cpp
  LIBS gyrocompass::component gyrocompass_component_test_support
  LABELS interop)

find_package(fastrtps 2.9 QUIET)
find_package(fastcdr QUIET)
find_program(GYROCOMPASS_FASTDDSGEN fastddsgen)

gyrocompass_test_dependency("${fastrtps_FOUND}" "Fast DDS 2.9 (find_package(fastrtps 2.9))"
  libfastrtps-dev "the Fast DDS interop test")
gyrocompass_test_dependency("${fastcdr_FOUND}" "Fast CDR (find_package(fastcdr))" libfastcdr-dev
  "the Fast DDS interop test")
gyrocompass_test_dependency("${GYROCOMPASS_FASTDDSGEN}" "fastddsgen" fastddsgen
  "the Fast DDS interop test")
if(NOT fastrtps_FOUND OR NOT fastcdr_FOUND OR NOT GYROCOMPASS_FASTDDSGEN)
  add_test(NAME FastDdsInterop.Skipped
    COMMAND ${CMAKE_COMMAND} -E echo
      "SKIPPED: Fast DDS 2.9 (libfastrtps-dev) or fastddsgen not installed (scripts/setup.sh)")
  set_tests_properties(FastDdsInterop.Skipped PROPERTIES
    SKIP_REGULAR_EXPRESSION "SKIPPED:" LABELS "interop")
  return()
endif()

# fastddsgen: one .cxx/.h pair and one PubSubTypes pair per IDL file.
set(gen_dir "${CMAKE_CURRENT_BINARY_DIR}/fastdds")
set(gen_sources)
foreach(idl "${PROJECT_SOURCE_DIR}/idl/gyrocompass.idl" "${PROJECT_SOURCE_DIR}/idl/ros2/ros2_messages.idl")
  get_filename_component(stem "${idl}" NAME_WE)
  set(outputs "${gen_dir}/${stem}.cxx" "${gen_dir}/${stem}.h"
              "${gen_dir}/${stem}PubSubTypes.cxx" "${gen_dir}/${stem}PubSubTypes.h")
  add_custom_command(OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory "${gen_dir}"
    COMMAND "${GYROCOMPASS_FASTDDSGEN}" -replace -d "${gen_dir}" "${idl}"
    DEPENDS "${idl}"
    COMMENT "fastddsgen ${stem}.idl"
    VERBATIM)
  list(APPEND gen_sources "${gen_dir}/${stem}.cxx" "${gen_dir}/${stem}PubSubTypes.cxx")
endforeach()

# Generated code is not ours: no project warning set; its headers are included as SYSTEM.
add_library(gyrocompass_fastdds_types STATIC ${gen_sources})
target_include_directories(gyrocompass_fastdds_types SYSTEM PUBLIC "${gen_dir}")
target_link_libraries(gyrocompass_fastdds_types PUBLIC fastrtps fastcdr)

# Domains: 180-181 Cyclone -> Fast DDS Heading/Attitude and the mirror with generated ROS types;
# 230 Fast DDS -> gyrocompass (Position, Command); 231 Health, ImuSample, Calibration; 232 the
# mirror read with types written from the ROS 2 message definitions (ros2/); 188-189 Fast DDS ->
# gyrocompass Velocity and Depth, gyrocompass -> Fast DDS Navigation and the Odometry mirror.
# Cyclone caps domain ids at 232, so this is the end of the range.
gyrocompass_add_gtest(gyrocompass_interop_tests
  SOURCES fastdds_interop_test.cpp fastdds_inputs_test.cpp fastdds_status_topics_test.cpp
    fastdds_aiding_test.cpp ros2_layout_reader_test.cpp fastdds_asan_options.cpp
  LIBS gyrocompass_fastdds_types gyrocompass::estimator gyrocompass_component_test_support
    nlohmann_json::nlohmann_json
  LABELS interop)
target_include_directories(gyrocompass_interop_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(gyrocompass_interop_tests PRIVATE
  GYROCOMPASS_EXE="$<TARGET_FILE:gyrocompass>")
add_dependencies(gyrocompass_interop_tests gyrocompass)
