# The layer rules, checked at configure time.
#
# gyrocompass_check_links(<target> <allowed>...)
#   Fails the configure if <target> links (PUBLIC, PRIVATE or INTERFACE) anything not in
#   <allowed>, so that the dependency direction cannot erode silently. Every library target
#   named gyrocompass_* must be checked once: gyrocompass_check_every_library() (called at the
#   end of the top-level CMakeLists.txt) fails the configure for a library nobody checked.
function(gyrocompass_check_links target)
  get_target_property(type ${target} TYPE)
  set(links "")
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    get_target_property(links ${target} LINK_LIBRARIES)
  endif()
  get_target_property(interface_links ${target} INTERFACE_LINK_LIBRARIES)
  foreach(lib IN LISTS links interface_links)
    # $<LINK_ONLY:x> is how CMake records a PRIVATE link of a static library in its interface.
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" lib "${lib}")
    if(lib AND NOT lib IN_LIST ARGN)
      message(FATAL_ERROR "${target} must link only '${ARGN}', not '${lib}'")
    endif()
  endforeach()
  set_property(GLOBAL APPEND PROPERTY GYROCOMPASS_CHECKED_LIBRARIES ${target})
endfunction()

# gyrocompass_check_every_library(<dir>...): every gyrocompass_* library defined in <dir> (and
# below) went through gyrocompass_check_links().
function(gyrocompass_check_every_library)
  get_property(checked GLOBAL PROPERTY GYROCOMPASS_CHECKED_LIBRARIES)
  set(pending ${ARGN})
  while(pending)
    list(POP_FRONT pending dir)
    get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
    list(APPEND pending ${subdirs})
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(target IN LISTS targets)
      get_target_property(type ${target} TYPE)
      # *_generated: the targets idlc_generate() makes (Cyclone's, not ours).
      if(type MATCHES "LIBRARY$" AND target MATCHES "^gyrocompass_" AND NOT target MATCHES
         "_generated$" AND NOT target IN_LIST checked)
        message(FATAL_ERROR "${target} (${dir}): no gyrocompass_check_links() call states what it "
                            "may link (cmake/GyrocompassLayers.cmake)")
      endif()
    endforeach()
  endwhile()
endfunction()
