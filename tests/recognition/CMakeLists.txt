# Seed 001's recognizer on synthetic objects: no renderer, no GL.
semloc_add_test(recognition_test
  SOURCES
    learning_test.cpp
    local_features_test.cpp
    matching_test.cpp
    object_database_test.cpp
    recognizer_test.cpp
    synthetic_objects.cpp synthetic_objects.h
  LIBS semloc::recognition opencv_core opencv_imgproc opencv_features2d)
