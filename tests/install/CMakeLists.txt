# install.consumer: `cmake --install` this build into a temporary prefix, then configure, build
# and run tests/install/consumer against it (find_package(gyrocompass), gyrocompass::estimator,
# topic types generated from the installed IDL). The consumer is built with this build's compilers
# and flags: a sanitizer build installs instrumented libraries, which need the runtime at link.
add_test(NAME install.consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DC_COMPILER=${CMAKE_C_COMPILER}
    "-DCONSUMER_FLAGS=${CMAKE_CXX_FLAGS}"
    "-DCONSUMER_LINK_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install.consumer PROPERTIES LABELS install TIMEOUT 300)
