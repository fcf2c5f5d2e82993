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

# semloc_add_isa_bits_test(NAME MAIN main.cpp SHIPPED lib OPTIONS_OF target WHAT text
#                          SOURCES ... LIBS ... [BASELINE_DEFINES ...] [ISA_DEFINES ...])
# Same input, same bits on every CPU: MAIN prints a hash of what the code under test computes.
# It is built once against the shipped library (SHIPPED: its loops picked at load time) and
# once per instruction set from SOURCES with the loops compiled for that set only
# (SEMLOC_SIMD_CLONES, core/simd_clones.h) and OPTIONS_OF's compile options (no FMA
# contraction); the test fails unless every binary the CPU runs prints the same hash. Not a
# GoogleTest: each binary is a copy of the code, so each is built from its sources.
function(semloc_add_isa_bits_test name)
  cmake_parse_arguments(ARG "" "MAIN;SHIPPED;OPTIONS_OF;WHAT"
                        "SOURCES;LIBS;BASELINE_DEFINES;ISA_DEFINES" ${ARGN})
  if(NOT (CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64"
          AND CMAKE_SYSTEM_NAME STREQUAL "Linux"))
    return()
  endif()
  get_target_property(options ${ARG_OPTIONS_OF} COMPILE_OPTIONS)
  add_executable(${name}_shipped ${ARG_MAIN})
  target_link_libraries(${name}_shipped PRIVATE ${ARG_SHIPPED})
  target_include_directories(${name}_shipped PRIVATE ${SEMLOC_SOURCE_DIR})
  set(binaries "shipped=$<TARGET_FILE:${name}_shipped>")
  foreach(isa baseline v3 v4)
    set(target ${name}_${isa})
    add_executable(${target} ${ARG_MAIN} ${ARG_SOURCES})
    target_link_libraries(${target} PRIVATE ${ARG_LIBS})
    target_include_directories(${target} PRIVATE ${SEMLOC_SOURCE_DIR})
    if(options)
      target_compile_options(${target} PRIVATE ${options})
    endif()
    if(isa STREQUAL "baseline")
      target_compile_definitions(${target} PRIVATE SEMLOC_SIMD_CLONES= ${ARG_BASELINE_DEFINES})
    else()
      target_compile_definitions(${target} PRIVATE
        "SEMLOC_SIMD_CLONES=__attribute__((target(\"arch=x86-64-${isa}\")))"
        "SEMLOC_ISA_BITS_LEVEL=\"x86-64-${isa}\"" ${ARG_ISA_DEFINES})
    endif()
    list(APPEND binaries "${isa}=$<TARGET_FILE:${target}>")
  endforeach()
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} "-DBINARIES=${binaries}" "-DWHAT=${ARG_WHAT}"
                   -P ${SEMLOC_SOURCE_DIR}/tests/support/isa_bits_compare.cmake)
endfunction()

foreach(module core scenes sim detection recognition depth multimodal localization harness stress apps fuzz
               python install)
  if(module STREQUAL "python" AND NOT SEMLOC_BUILD_PYTHON)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# The module floors (docs/design.md): every include points down, internals stay inside.
add_test(NAME layout_includes
         COMMAND ${CMAKE_COMMAND} -DROOT=${SEMLOC_SOURCE_DIR} -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_includes.cmake)
