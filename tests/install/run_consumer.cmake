# cmake -DBUILD_DIR=... -DCONSUMER_SOURCE_DIR=... -DWORK_DIR=... [-DCXX_COMPILER=...] [-DC_COMPILER=...]
#       [-DCONSUMER_FLAGS=...] [-DCONSUMER_LINK_FLAGS=...] -P run_consumer.cmake
foreach(var BUILD_DIR CONSUMER_SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_consumer.cmake: -D${var}= is required")
  endif()
endforeach()

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${step} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${step}: ok")
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${WORK_DIR}")
run("install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")

# The layout a package consumer relies on.
foreach(f bin/gyrocompass share/gyrocompass/idl/gyrocompass.idl
          share/gyrocompass/gyrocompass.example.yaml share/gyrocompass/cyclonedds-tether.xml
          lib/systemd/system/gyrocompass@.service
          include/gyrocompass/estimator/alignment/triad.hpp include/gyrocompass/common/units.hpp
          include/gyrocompass/nmea/sentences.hpp)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "installed tree lacks ${f}")
  endif()
endforeach()
file(GLOB_RECURSE config_files "${prefix}/*/gyrocompassConfig.cmake")
if(NOT config_files)
  message(FATAL_ERROR "installed tree lacks gyrocompassConfig.cmake")
endif()

set(compiler_arg)
if(CXX_COMPILER)
  list(APPEND compiler_arg "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif()
if(C_COMPILER)
  list(APPEND compiler_arg "-DCMAKE_C_COMPILER=${C_COMPILER}")
endif()
if(CONSUMER_FLAGS)
  list(APPEND compiler_arg "-DCMAKE_CXX_FLAGS=${CONSUMER_FLAGS}" "-DCMAKE_C_FLAGS=${CONSUMER_FLAGS}")
endif()
if(CONSUMER_LINK_FLAGS)
  list(APPEND compiler_arg "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_LINK_FLAGS}")
endif()
run("configure consumer" ${CMAKE_COMMAND} -S "${CONSUMER_SOURCE_DIR}" -B "${WORK_DIR}/build"
    "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release ${compiler_arg})
run("build consumer" ${CMAKE_COMMAND} --build "${WORK_DIR}/build" --parallel 2)
run("run consumer" "${WORK_DIR}/build/consumer")
message(STATUS "${last_output}")
run("installed gyrocompass --help" "${prefix}/bin/gyrocompass" --help)
