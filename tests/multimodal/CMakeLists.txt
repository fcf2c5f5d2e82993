# Seed 002's multi-modal detector pieces on synthetic data: no GL context.
semloc_add_test(multimodal_test
  SOURCES
    boosting_test.cpp
    evaluation_test.cpp
    features_3d_test.cpp
    image_detector_test.cpp
    logistic_test.cpp
    multimodal_detector_test.cpp
    patch_features_test.cpp
    training_windows_test.cpp
  LIBS semloc::multimodal semloc::core Eigen3::Eigen)

# The patch correlation gives the same bits with every instruction set's loops
# (core/simd_clones.h): one binary against the shipped library, one per instruction set.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND
   CMAKE_SYSTEM_NAME STREQUAL "Linux")
  get_target_property(isa_multimodal_options semloc_multimodal COMPILE_OPTIONS)
  add_executable(correlation_isa_bits_shipped correlation_isa_bits_main.cpp)
  target_link_libraries(correlation_isa_bits_shipped PRIVATE semloc::multimodal)
  set(isa_binaries "shipped=$<TARGET_FILE:correlation_isa_bits_shipped>")
  foreach(isa baseline v3 v4)
    set(target correlation_isa_bits_${isa})
    add_executable(${target} correlation_isa_bits_main.cpp
                   ${SEMLOC_SOURCE_DIR}/multimodal/internal/correlation.cpp)
    target_include_directories(${target} PRIVATE ${SEMLOC_SOURCE_DIR})
    if(isa_multimodal_options)
      target_compile_options(${target} PRIVATE ${isa_multimodal_options})
    endif()
    if(isa STREQUAL "baseline")
      target_compile_definitions(${target} PRIVATE SEMLOC_SIMD_CLONES=)
    else()
      target_compile_definitions(${target} PRIVATE
        "SEMLOC_SIMD_CLONES=__attribute__((target(\"arch=x86-64-${isa}\")))"
        "SEMLOC_ISA_BITS_LEVEL=\"x86-64-${isa}\"")
    endif()
    list(APPEND isa_binaries "${isa}=$<TARGET_FILE:${target}>")
  endforeach()
  add_test(NAME correlation_isa_bits
           COMMAND ${CMAKE_COMMAND} "-DBINARIES=${isa_binaries}"
                   "-DWHAT=the patch correlation's bits"
                   -P ${SEMLOC_SOURCE_DIR}/tests/detection/isa_bits_compare.cmake)
endif()
