# tests/<module>/ mirrors the library folders: one GoogleTest binary per module, plus a `_gl`
# binary for the tests that need an OpenGL (OSMesa) context. Those carry the label "gl", so
# `ctest -LE gl` runs everything else without one. Fixtures shared between modules' tests are in
# tests/support/.
# One precompiled header for the test binaries: GoogleTest, the standard library and Eigen.
# Binaries that link PCL compile with its -fPIC and so need a PCH of their own.
set(semloc_test_pch_headers
  <gmock/gmock.h> <gtest/gtest.h> <algorithm> <cmath> <cstdint> <filesystem> <fstream> <map>
  <memory> <optional> <random> <sstream> <string> <vector> <Eigen/Core>)
if(SEMLOC_PCH)
  add_library(semloc_test_pch OBJECT pch_anchor.cpp)
  target_link_libraries(semloc_test_pch PRIVATE GTest::gmock GTest::gtest Eigen3::Eigen)
  target_compile_definitions(semloc_test_pch PRIVATE SEMLOC_SOURCE_DIR="${SEMLOC_SOURCE_DIR}")
  target_precompile_headers(semloc_test_pch PRIVATE ${semloc_test_pch_headers})
endif()

function(semloc_add_test name)
  cmake_parse_arguments(ARG "" "LABELS" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gmock GTest::gtest_main)
  # Tests find shipped scenes, assets and their data through the source tree.
  target_compile_definitions(${name} PRIVATE SEMLOC_SOURCE_DIR="${SEMLOC_SOURCE_DIR}")
  if(SEMLOC_PCH AND "${ARG_LIBS}" MATCHES "pcl_")
    target_precompile_headers(${name} PRIVATE ${semloc_test_pch_headers})
  elseif(SEMLOC_PCH)
    target_precompile_headers(${name} REUSE_FROM semloc_test_pch)
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${SEMLOC_SOURCE_DIR}
    PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

foreach(module core scenes sim detection recognition localization harness apps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# The module floors (docs/design.md): every include points down, internals stay inside.
add_test(NAME layout_includes
         COMMAND ${CMAKE_COMMAND} -DROOT=${SEMLOC_SOURCE_DIR} -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_includes.cmake)
