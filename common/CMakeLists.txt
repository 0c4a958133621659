# gyrocompass::common: header-only helpers every layer may use (it links nothing, so linking it
# never changes a layer's allowed dependencies): units and constants, printf-style text
# formatting, range checks that throw with the value and the allowed range, the
# scheme://path?key=value URI splitter of the source and NMEA destination parsers.
add_library(gyrocompass_common INTERFACE)
add_library(gyrocompass::common ALIAS gyrocompass_common)
target_include_directories(gyrocompass_common INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(gyrocompass_common INTERFACE cxx_std_20)
set_target_properties(gyrocompass_common PROPERTIES EXPORT_NAME common)
gyrocompass_check_links(gyrocompass_common)
