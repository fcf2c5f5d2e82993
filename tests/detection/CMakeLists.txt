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

# The soft detector's hot loops (detection/internal/filters.h) give the same bits with every
# instruction set; its sources only: the rest of detection/ has no per-ISA code.
set(isa_detection_sources "")
foreach(source soft_detector.cpp features.cpp templates.cpp internal/filters.cpp
               internal/geometry.cpp internal/soft_level_pass.cpp internal/soft_templates.cpp)
  list(APPEND isa_detection_sources ${SEMLOC_SOURCE_DIR}/detection/${source})
endforeach()
semloc_add_isa_bits_test(detection_isa_bits
  MAIN isa_bits_main.cpp
  SHIPPED semloc::detection
  OPTIONS_OF semloc_detection
  WHAT "the soft detector's bits"
  SOURCES ${isa_detection_sources}
  LIBS semloc::core opencv_core opencv_imgproc opencv_imgcodecs
  BASELINE_DEFINES SEMLOC_NO_FMA_CLONES=
  ISA_DEFINES "SEMLOC_NO_FMA_CLONES=__attribute__((target(\"avx2\")))")
