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
# (core/simd_clones.h).
semloc_add_isa_bits_test(correlation_isa_bits
  MAIN correlation_isa_bits_main.cpp
  SHIPPED semloc::multimodal
  OPTIONS_OF semloc_multimodal
  WHAT "the patch correlation's bits"
  SOURCES ${SEMLOC_SOURCE_DIR}/multimodal/internal/correlation.cpp)
