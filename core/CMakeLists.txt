add_library(semloc_core
  angles.h
  annotations.cpp annotations.h
  bearing_heatmap.cpp bearing_heatmap.h
  bearings.cpp bearings.h
  camera_annotations.cpp camera_annotations.h
  camera_image.cpp camera_image.h
  coco.cpp coco.h
  dataset.cpp dataset.h dataset_reader.cpp
  degradation_model.cpp degradation_model.h
  error.cpp error.h
  frame.h
  image.h
  image_io.cpp image_io.h
  internal/dataset_json.cpp internal/dataset_json.h
  internal/pcd_header.cpp internal/pcd_header.h
  internal/camera_json.h internal/image_checks.h internal/json_numbers.h
  labelled_bearing.h
  laser_model.cpp laser_model.h
  laser_scan.cpp laser_scan.h
  object_map.cpp object_map.h
  odometry.cpp odometry.h
  opencv_bridge.h
  panorama.cpp panorama.h
  panorama_camera.cpp panorama_camera.h
  pcd_io.cpp pcd_io.h
  pinhole_camera.cpp pinhole_camera.h
  pose2.cpp pose2.h
  process_tuning.cpp process_tuning.h
  random.h
  simd_clones.h
  validation.cpp validation.h
  robot_model.cpp robot_model.h
  scene_representation.cpp scene_representation.h
  text_file.cpp text_file.h
)
add_library(semloc::core ALIAS semloc_core)
target_include_directories(semloc_core PUBLIC ${SEMLOC_SOURCE_DIR})
target_link_libraries(semloc_core
  PUBLIC Eigen3::Eigen
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json
          pcl_common pcl_io)
semloc_precompile(semloc_core)
