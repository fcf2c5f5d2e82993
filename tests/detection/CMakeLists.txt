semloc_add_test(detection_test
  SOURCES
    evaluation_test.cpp
    features_test.cpp
    hard_detector_test.cpp
    reference_detector.cpp reference_detector.h
    soft_detector_test.cpp
  LIBS semloc::detection opencv_core opencv_imgproc opencv_imgcodecs)

# Renders the station (OSMesa): labelled gl, a binary of its own so the fast suite above runs
# without a GL context.
semloc_add_test(detection_station_test
  SOURCES station_eval_test.cpp
  LIBS semloc::harness semloc::scenes
  LABELS gl)
