# Installs the build into a fresh prefix, builds tests/install/downstream against it with
# find_package(semloc CONFIG), runs it, and runs the installed binary and Python module from a
# folder outside both trees. Run by ctest as `install_downstream`:
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DPYTHON=... -P check_install.cmake
set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/elsewhere")

function(run_checked what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out
                  ERROR_VARIABLE err WORKING_DIRECTORY "${WORK_DIR}/elsewhere")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

run_checked("cmake --install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(installed bin/semloc lib/libsemloc.so include/semloc/harness/closed_loop.h
                  lib/cmake/semloc/semlocConfig.cmake share/semloc/scenes/station.yaml
                  share/semloc/scenes/assets/clock.obj share/semloc/suites/ci.yaml
)
  if(NOT EXISTS "${prefix}/${installed}")
    message(FATAL_ERROR "not installed: ${prefix}/${installed}")
  endif()
endforeach()

run_checked("configuring the downstream project"
  ${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/install/downstream" -B "${WORK_DIR}/downstream"
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run_checked("building the downstream project"
  ${CMAKE_COMMAND} --build "${WORK_DIR}/downstream" -j 2)
run_checked("running the downstream program" "${WORK_DIR}/downstream/downstream")
message(STATUS "downstream:\n${out}")
if(NOT out MATCHES "data ${prefix}/share/semloc\n")
  message(FATAL_ERROR "the installed library did not find the installed scenes:\n${out}")
endif()
if(NOT out MATCHES "scene station-main-hall\nsteps 3\nerror_m [0-9.e+-]+\n")
  message(FATAL_ERROR "unexpected downstream output:\n${out}")
endif()

run_checked("the installed binary" "${prefix}/bin/semloc" run --detector oracle --steps 2
            --width 256 --height 64 --particles 300)
if(NOT out MATCHES "\"scene\": \"station-main-hall\"")
  message(FATAL_ERROR "the installed binary did not run the installed station:\n${out}")
endif()

if(NOT PYTHON)
  message(STATUS "installed, built against and ran (no Python module): ${prefix}")
  return()
endif()
run_checked("the installed Python module" ${CMAKE_COMMAND} -E env
  "PYTHONPATH=${prefix}/lib/python3/dist-packages" ${PYTHON} -c
  "import semloc\nprint(semloc.__file__)\nprint(semloc.Scene.load('${prefix}/share/semloc/scenes/office.yaml').name)")
if(NOT out MATCHES "^${prefix}/lib/python3/dist-packages/semloc/__init__.py\noffice")
  message(FATAL_ERROR "python imported semloc from elsewhere:\n${out}")
endif()
message(STATUS "installed, built against and ran: ${prefix}")
