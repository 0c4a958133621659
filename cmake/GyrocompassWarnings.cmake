# gyrocompass_warnings(<target>): the project's warning set, applied per target so that
# generated code (idlc output) is not held to it.
function(gyrocompass_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion-null)
  if(GYROCOMPASS_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
