semloc_add_test(detection_test
  SOURCES
    bearing_detectors_test.cpp
    class_bands_test.cpp
    evaluation_test.cpp
    features_test.cpp
    hard_detector_test.cpp
    heatmap_conditioning_test.cpp
    oracle_detector_test.cpp
    soft_detector_test.cpp
  LIBS semloc::detection semloc::detection_reference opencv_core opencv_imgproc opencv_imgcodecs)

# Same input, same bits on every CPU: the detector's hot loops (GCC clones picked at load time,
# detection/internal/filters.h) compiled for one instruction set per binary, with the library's
# own compile options (no FMA contraction), against the shipped library. Not a GoogleTest: each
# binary is a whole copy of detection/, so each is built from its sources.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND
   CMAKE_SYSTEM_NAME STREQUAL "Linux")
  # The soft detector's sources only: the rest of detection/ has no per-ISA code.
  set(isa_detection_sources "")
  foreach(source soft_detector.cpp features.cpp templates.cpp internal/filters.cpp
                 internal/geometry.cpp internal/soft_level_pass.cpp internal/soft_templates.cpp)
    list(APPEND isa_detection_sources ${SEMLOC_SOURCE_DIR}/detection/${source})
  endforeach()
  get_target_property(isa_detection_options semloc_detection COMPILE_OPTIONS)
  add_executable(detection_isa_bits_shipped isa_bits_main.cpp)
  target_link_libraries(detection_isa_bits_shipped PRIVATE semloc::detection)
  set(isa_binaries "shipped=$<TARGET_FILE:detection_isa_bits_shipped>")
  foreach(isa baseline v3 v4)
    set(target detection_isa_bits_${isa})
    add_executable(${target} isa_bits_main.cpp ${isa_detection_sources})
    target_link_libraries(${target} PRIVATE semloc::core opencv_core opencv_imgproc
                          opencv_imgcodecs)
    if(isa_detection_options)
      target_compile_options(${target} PRIVATE ${isa_detection_options})
    endif()
    if(isa STREQUAL "baseline")
      target_compile_definitions(${target} PRIVATE SEMLOC_SIMD_CLONES= SEMLOC_NO_FMA_CLONES=)
    else()
      target_compile_definitions(${target} PRIVATE
        "SEMLOC_SIMD_CLONES=__attribute__((target(\"arch=x86-64-${isa}\")))"
        "SEMLOC_NO_FMA_CLONES=__attribute__((target(\"avx2\")))"
        "SEMLOC_ISA_BITS_LEVEL=\"x86-64-${isa}\"")
    endif()
    list(APPEND isa_binaries "${isa}=$<TARGET_FILE:${target}>")
  endforeach()
  add_test(NAME detection_isa_bits
           COMMAND ${CMAKE_COMMAND} "-DBINARIES=${isa_binaries}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/isa_bits_compare.cmake)
endif()
