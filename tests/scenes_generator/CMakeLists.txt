semloc_add_test(scenes_generator_test
  SOURCES generator_test.cpp
  LIBS semloc::scenes_generator semloc::scenes opencv_core)
