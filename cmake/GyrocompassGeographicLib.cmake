# GeographicLib 2.1 on Debian ships only a Find module (in /usr/share/cmake/geographiclib);
# wrap its variables in an imported target GeographicLib::GeographicLib so that consumers link a
# target like any other. Used by this build (GyrocompassDependencies.cmake) and installed next to
# gyrocompassConfig.cmake, which includes it to recreate the target for the exported static
# libraries (gyrocompass::estimator links it privately: $<LINK_ONLY:...>).
#
# gyrocompass_find_geographiclib([REQUIRED] [QUIET]) sets GeographicLib_FOUND.
macro(gyrocompass_find_geographiclib)
  if(NOT TARGET GeographicLib::GeographicLib)
    list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
    find_package(GeographicLib ${ARGN})
    if(GeographicLib_FOUND AND NOT TARGET GeographicLib::GeographicLib)
      add_library(GeographicLib::GeographicLib UNKNOWN IMPORTED)
      set_target_properties(GeographicLib::GeographicLib PROPERTIES
        IMPORTED_LOCATION "${GeographicLib_LIBRARIES}"
        INTERFACE_INCLUDE_DIRECTORIES "${GeographicLib_INCLUDE_DIRS}")
    endif()
  else()
    set(GeographicLib_FOUND TRUE)
  endif()
endmacro()
