# tests/<module>/ mirrors the library folders: one GoogleTest binary per module, plus a `_gl`
# binary for the tests that need an OpenGL (OSMesa) context. Those carry the label "gl", so
# `ctest -LE gl` runs everything else without one. Fixtures shared between modules' tests are in
# tests/support/.
# Each test binary compiles as one translation unit (a unity build): GoogleTest's headers are
# parsed once per binary instead of once per file, which takes about a third off a build from
# scratch on 2 cores (docs/testing.md). Helpers in test files' anonymous namespaces therefore
# need names unique within their binary. -DSEMLOC_UNITY_TESTS=OFF compiles file by file (faster
# when editing one test).
option(SEMLOC_UNITY_TESTS "Compile each test binary as one translation unit" ON)

function(semloc_add_test name)
  cmake_parse_arguments(ARG "" "LABELS" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gmock GTest::gtest_main)
  # Tests find shipped scenes, assets and their data through the source tree.
  target_compile_definitions(${name} PRIVATE SEMLOC_SOURCE_DIR="${SEMLOC_SOURCE_DIR}")
  if(SEMLOC_UNITY_TESTS)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${SEMLOC_SOURCE_DIR}
    PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

foreach(module core scenes sim detection recognition depth multimodal localization harness stress apps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# The module floors (docs/design.md): every include points down, internals stay inside.
add_test(NAME layout_includes
         COMMAND ${CMAKE_COMMAND} -DROOT=${SEMLOC_SOURCE_DIR} -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_includes.cmake)
