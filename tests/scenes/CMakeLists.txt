semloc_add_test(scenes_test
  SOURCES scene_test.cpp scene_errors_test.cpp scene_to_yaml_test.cpp detector_settings_test.cpp
          mesh_header_test.cpp
          scene_test_util.h ../support/scene_files.h
  LIBS semloc::scenes)
# The asset generator (scenes/generator) and the shipped scenes it builds.
semloc_add_test(scenes_generator_test
  SOURCES generator_test.cpp
  LIBS semloc::scenes_generator semloc::scenes opencv_core)
