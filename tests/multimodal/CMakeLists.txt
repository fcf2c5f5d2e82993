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
