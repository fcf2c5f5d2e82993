# Fuzz targets (docs/fuzzing.md): one LLVMFuzzerTestOneInput per reader, in two builds.
#  - Always (with the tests): <name>_replay runs the target on its seed corpus and its kept
#    crashers with any compiler, as the CTest test fuzz_<name>_corpus.
#  - With -DSEMLOC_FUZZ=ON (clang; scripts/fuzz): <name>_fuzzer, linked with libFuzzer.
add_library(semloc_fuzz_input STATIC fuzz_input.cpp fuzz_input.h)
add_library(semloc::fuzz_input ALIAS semloc_fuzz_input)
target_include_directories(semloc_fuzz_input PUBLIC ${SEMLOC_SOURCE_DIR})
target_compile_definitions(semloc_fuzz_input PRIVATE SEMLOC_SOURCE_DIR="${SEMLOC_SOURCE_DIR}")

function(semloc_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  if(SEMLOC_FUZZ)
    add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
    target_link_libraries(${name}_fuzzer PRIVATE semloc::fuzz_input ${ARG_LIBS})
    target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  endif()
  if(SEMLOC_BUILD_TESTS)
    add_executable(${name}_replay ${name}_fuzzer.cpp replay_main.cpp)
    target_link_libraries(${name}_replay PRIVATE semloc::fuzz_input ${ARG_LIBS})
    add_test(NAME fuzz_${name}_corpus
             COMMAND ${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
endfunction()

semloc_add_fuzzer(scene LIBS semloc::scenes semloc::core)
semloc_add_fuzzer(suite LIBS semloc::stress semloc::core)
semloc_add_fuzzer(dataset LIBS semloc::core pcl_common)
semloc_add_fuzzer(pcd LIBS semloc::core pcl_common)
semloc_add_fuzzer(mesh LIBS semloc::scenes semloc::core)
