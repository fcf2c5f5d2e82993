# Seed 002's multi-modal object detector: the patch-dictionary image features (sec. 4.1), the
# 17-D 3D features of a window of the scene representation (eq. 5-11) and the logistic model
# over 2D and 3D features (eq. 12). On core
# only, so it runs on recorded data.
add_library(semloc_multimodal
  boosting.cpp boosting.h
  evaluation.cpp evaluation.h
  features_3d.cpp features_3d.h
  image_detector.cpp image_detector.h
  internal/correlation.cpp internal/correlation.h internal/grid_responses.h
  logistic.cpp logistic.h
  multimodal_detector.cpp multimodal_detector.h
  patch_features.cpp patch_features.h
  training_windows.cpp training_windows.h
)
add_library(semloc::multimodal ALIAS semloc_multimodal)
target_link_libraries(semloc_multimodal
  PUBLIC semloc::core Eigen3::Eigen
  PRIVATE opencv_core opencv_imgproc opencv_ml)
# No FMA contraction: the correlation's per-instruction-set loops (core/simd_clones.h) then round
# as the baseline x86-64 version does, so a detector gives the same scores on every CPU.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(semloc_multimodal PRIVATE -ffp-contract=off)
endif()
semloc_precompile(semloc_multimodal)
