# gyrocompass: the executable and composition root, the only CLI11 user. Each subcommand
# (run | align | echo | monitor | simulate | calibrate | allan | bearing | send) parses its options here
# and calls a library: the component (DDS), the tools (offline jobs) or the simulator.
add_executable(gyrocompass
  main.cpp
  align_command.cpp
  echo_command.cpp
  monitor_command.cpp
  run_command.cpp
  simulate_command.cpp
  overrides.cpp
  calibration_option.cpp
  calibrate_command.cpp
  allan_command.cpp
  bearing_command.cpp
  send_command.cpp)
target_link_libraries(gyrocompass PRIVATE
  gyrocompass::component
  gyrocompass::runtime
  gyrocompass::tools
  gyrocompass::sources
  gyrocompass::hal_sim
  gyrocompass::common
  CLI11::CLI11
  spdlog::spdlog)
gyrocompass_warnings(gyrocompass)

include(GNUInstallDirs)
install(TARGETS gyrocompass RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
