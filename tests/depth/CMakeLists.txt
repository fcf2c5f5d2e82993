# Seed 002's depth super-resolution on synthetic images: no GL context.
semloc_add_test(depth_test
  SOURCES
    normals_test.cpp
    registration_test.cpp
    super_resolution_test.cpp
    warm_start_test.cpp
  LIBS semloc::depth semloc::core Eigen3::Eigen)
