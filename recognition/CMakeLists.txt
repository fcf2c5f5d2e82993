# Seed 001's object recognizer: local features (G-RIF, SIFT), CFCM learning, Hough voting and
# similarity verification, and the detector that puts it behind detection's interface. On core
# and detection only, so it runs on recorded data and real robots; training views come from
# harness/.
add_library(semloc_recognition
  feature_detector.cpp feature_detector.h
  grif.cpp grif.h
  internal/extractor_input.h
  internal/matching.cpp internal/matching.h
  learning.cpp learning.h
  local_features.cpp local_features.h
  object_database.cpp object_database.h
  recognizer.cpp recognizer.h
)
add_library(semloc::recognition ALIAS semloc_recognition)
target_link_libraries(semloc_recognition
  PUBLIC semloc::core semloc::detection
  PRIVATE opencv_core opencv_imgproc opencv_features2d opencv_flann opencv_calib3d
          nlohmann_json::nlohmann_json)
semloc_precompile(semloc_recognition)
