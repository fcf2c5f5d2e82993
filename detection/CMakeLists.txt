# Soft (seed 000) and hard detectors on core types only: nothing from sim/ (DESIGN.md).
add_library(semloc_detection
  evaluation.cpp evaluation.h
  features.cpp features.h
  hard_detector.cpp hard_detector.h
  internal/filters.cpp internal/filters.h
  internal/geometry.cpp internal/geometry.h
  soft_detector.cpp soft_detector.h
  templates.cpp templates.h
)
add_library(semloc::detection ALIAS semloc_detection)
target_link_libraries(semloc_detection
  PUBLIC semloc::core
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
