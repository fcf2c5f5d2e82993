# Soft (seed 000) and hard detectors on core types only: nothing from sim/ (DESIGN.md).
add_library(semloc_detection
  evaluation.cpp evaluation.h
  features.cpp features.h
  hard_detector.cpp hard_detector.h
  internal/filters.cpp internal/filters.h
  internal/geometry.cpp internal/geometry.h
  internal/soft_level_pass.cpp internal/soft_level_pass.h
  internal/soft_templates.cpp internal/soft_templates.h
  soft_detector.cpp soft_detector.h
  templates.cpp templates.h
)
add_library(semloc::detection ALIAS semloc_detection)
target_link_libraries(semloc_detection
  PUBLIC semloc::core
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
# No FMA contraction: the hot loops' AVX-512 / AVX2 clones (internal/filters.h) then compute every
# lane with the same roundings as the baseline x86-64 version, so a panorama gives the same bits
# on every CPU (tests/detection/isa_bits_test). With contraction, about half the heatmap values
# differed in the last bits (up to 2e-6 in HOGE) between an AVX2 and a pre-AVX2 machine.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(semloc_detection PRIVATE -ffp-contract=off)
endif()

# The loop-by-loop reference soft detector, for tests/detection and bench/ only.
if(SEMLOC_BUILD_TESTS OR SEMLOC_BUILD_BENCH)
  add_subdirectory(reference)
endif()
