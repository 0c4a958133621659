# What the tests need beyond the build (Fast DDS, DDS Security plugins, gpsd, tmux, gnuplot, ...).
#
# gyrocompass_test_dependency(<found> <what> <debian package> <consequence>)
#   <found> is true when the dependency is present. When it is not:
#   - with GYROCOMPASS_REQUIRE_ALL=ON (the "ci" and "asan" presets, i.e. CI and scripts/test.sh)
#     configuring fails and names the Debian package: a test that should run here never turns
#     into a silent skip;
#   - otherwise a warning says what is skipped (<consequence>) and the caller registers the
#     test as skipped (ctest reports it as "Not Run", with the reason).
option(GYROCOMPASS_REQUIRE_ALL
  "Every test dependency must be installed: a missing one is a configure error (CI)" OFF)

function(gyrocompass_test_dependency found what debian consequence)
  if(found)
    return()
  endif()
  if(GYROCOMPASS_REQUIRE_ALL)
    message(FATAL_ERROR "gyrocompass: ${what} not found; install Debian package '${debian}' "
      "(scripts/setup.sh does). GYROCOMPASS_REQUIRE_ALL=ON: ${consequence} would otherwise be "
      "skipped.")
  endif()
  message(WARNING "gyrocompass: ${what} not found (Debian package '${debian}'): ${consequence} "
    "skipped. Configure with -DGYROCOMPASS_REQUIRE_ALL=ON to make this an error.")
endfunction()

# A configure-time check that a program exists, for tests that look for it at run time.
# gyrocompass_test_program(<program> <debian package> <consequence>)
function(gyrocompass_test_program program debian consequence)
  string(MAKE_C_IDENTIFIER "GYROCOMPASS_PROGRAM_${program}" var)
  find_program(${var} ${program} PATHS /usr/sbin /sbin /usr/bin)
  if(${var})
    gyrocompass_test_dependency(TRUE "${program}" "${debian}" "${consequence}")
  else()
    gyrocompass_test_dependency(FALSE "the program '${program}'" "${debian}" "${consequence}")
  endif()
endfunction()
