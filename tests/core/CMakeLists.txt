semloc_add_test(core_test
  SOURCES
    angles_test.cpp
    annotations_test.cpp
    bearing_heatmap_test.cpp
    bearings_test.cpp
    coco_test.cpp
    dataset_meta_test.cpp
    error_test.cpp
    image_io_test.cpp
    laser_model_test.cpp
    object_map_test.cpp
    panorama_camera_test.cpp
    camera_image_test.cpp
    pinhole_camera_test.cpp
    pose2_test.cpp
    random_test.cpp
  LIBS semloc::core)
