# A sanitized libsemloc needs the sanitizers' runtime in every program that links it; the
# downstream project does not build with them.
if(SEMLOC_SANITIZE OR SEMLOC_SANITIZE_THREAD)
  return()
endif()
# `cmake --install` and a downstream project built against the installed package. It installs
# the whole build (the binary, libsemloc, the Python module), so it needs every target built.
add_test(NAME install_downstream
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${SEMLOC_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work -DPYTHON=${SEMLOC_PYTHON_EXECUTABLE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
set_tests_properties(install_downstream PROPERTIES LABELS "gl;install" TIMEOUT 600)
