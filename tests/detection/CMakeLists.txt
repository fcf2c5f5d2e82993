semloc_add_test(detection_test
  SOURCES
    evaluation_test.cpp
    features_test.cpp
    hard_detector_test.cpp
    reference_detector.cpp reference_detector.h
    soft_detector_test.cpp
  LIBS semloc::detection opencv_core opencv_imgproc opencv_imgcodecs)
