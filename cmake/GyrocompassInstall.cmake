# Install layout and the exported CMake package (included by the top-level CMakeLists.txt after
# every layer is defined). estimator and config carry their own install(TARGETS) rules; the
# common helpers, the HAL libraries, the NMEA library, headers, IDL, configuration, systemd unit and the package
# files are installed here.
#
#   bin/gyrocompass
#   lib/<multiarch>/libgyrocompass_*.a
#   include/gyrocompass/{common,estimator,config,hal,nmea}/...
#   share/gyrocompass/idl/gyrocompass.idl
#   share/gyrocompass/gyrocompass.example.yaml, share/gyrocompass/cyclonedds-tether.xml
#   lib/<multiarch>/cmake/gyrocompass/gyrocompass{Config,ConfigVersion,Targets*}.cmake
#   lib/systemd/system/gyrocompass@.service
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(GYROCOMPASS_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/gyrocompass"
  CACHE STRING "Where gyrocompassConfig.cmake goes (relative to the prefix)")
set(GYROCOMPASS_SYSTEMD_UNIT_DIR "lib/systemd/system"
  CACHE STRING "Where gyrocompass@.service goes (relative to the prefix)")

install(TARGETS gyrocompass_common gyrocompass_hal gyrocompass_hal_sim gyrocompass_sources
    gyrocompass_nmea
  EXPORT gyrocompassTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

foreach(dir common/include hal/include hal/sim/include hal/sources/include component/nmea/include)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/${dir}/" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()

install(FILES "${PROJECT_SOURCE_DIR}/idl/gyrocompass.idl"
  DESTINATION ${CMAKE_INSTALL_DATADIR}/gyrocompass/idl)
install(FILES "${PROJECT_SOURCE_DIR}/packaging/cyclonedds-tether.xml"
  DESTINATION ${CMAKE_INSTALL_DATADIR}/gyrocompass)

# systemd: gyrocompass@<name>.service runs `gyrocompass run --config <sysconfdir>/gyrocompass/<name>.yaml`.
configure_file("${PROJECT_SOURCE_DIR}/packaging/gyrocompass@.service.in"
  "${PROJECT_BINARY_DIR}/packaging/gyrocompass@.service" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/packaging/gyrocompass@.service"
  DESTINATION ${GYROCOMPASS_SYSTEMD_UNIT_DIR})

install(EXPORT gyrocompassTargets
  NAMESPACE gyrocompass::
  DESTINATION ${GYROCOMPASS_INSTALL_CMAKEDIR})
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/gyrocompassConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/gyrocompassConfig.cmake"
  INSTALL_DESTINATION ${GYROCOMPASS_INSTALL_CMAKEDIR}
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/gyrocompassConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
    "${PROJECT_BINARY_DIR}/gyrocompassConfig.cmake"
    "${PROJECT_BINARY_DIR}/gyrocompassConfigVersion.cmake"
    "${PROJECT_SOURCE_DIR}/cmake/GyrocompassGeographicLib.cmake"
  DESTINATION ${GYROCOMPASS_INSTALL_CMAKEDIR})

# Debian package: `cpack -G DEB` in the build directory (prefix /usr; shlibdeps finds the runtime
# libraries of the executable).
set(CPACK_PACKAGE_NAME gyrocompass)
set(CPACK_PACKAGE_VENDOR "gyrocompass")
set(CPACK_PACKAGE_CONTACT "gyrocompass maintainers <gyrocompass@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Development files need the headers of the public dependencies.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libeigen3-dev, libgeographiclib-dev, libyaml-cpp-dev")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "cyclonedds-tools")
include(CPack)
