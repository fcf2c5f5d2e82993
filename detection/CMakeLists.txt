# Detectors behind one interface (soft and hard of seed 000, the oracle) on core types only:
# nothing from sim/ or localization/, so they run on recorded data and real robots.
add_library(semloc_detection
  bearing_detectors.cpp bearing_detectors.h
  class_bands.cpp class_bands.h
  detector.h
  evaluation.cpp evaluation.h
  features.cpp features.h
  hard_detector.cpp hard_detector.h
  heatmap_conditioning.cpp heatmap_conditioning.h
  internal/filters.cpp internal/filters.h
  internal/geometry.cpp internal/geometry.h
  internal/soft_level_pass.cpp internal/soft_level_pass.h
  internal/soft_templates.cpp internal/soft_templates.h
  oracle_detector.cpp oracle_detector.h
  soft_detector.cpp soft_detector.h
  templates.cpp templates.h
)
add_library(semloc::detection ALIAS semloc_detection)
target_link_libraries(semloc_detection
  PUBLIC semloc::core
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
# No FMA contraction: the hot loops' AVX-512 / AVX2 clones (internal/filters.h) then compute every
# lane with the same roundings as the baseline x86-64 version, so a panorama gives the same bits
# on every CPU (ctest detection_isa_bits). With contraction the last bits differed between an AVX2
# and a pre-AVX2 machine (docs/detection.md).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(semloc_detection PRIVATE -ffp-contract=off)
endif()

# The loop-by-loop reference soft detector, for tests/detection and bench/ only.
if(SEMLOC_BUILD_TESTS OR SEMLOC_BUILD_BENCH)
  add_subdirectory(reference)
endif()
semloc_precompile(semloc_detection)
