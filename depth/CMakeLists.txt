# Seed 002's depth super-resolution: the MRF of eq. 1-3 and Diebel and Thrun's baseline, on a
# camera image and the laser depths projected into it. On core only: it runs on recorded data.
add_library(semloc_depth
  baselines.cpp baselines.h
  huber.h
  internal/energies.cpp internal/energies.h
  internal/nearest_depths.h
  normals.cpp normals.h
  registration.cpp registration.h
  super_resolution.cpp super_resolution.h
  warm_start.cpp warm_start.h
)
add_library(semloc::depth ALIAS semloc_depth)
target_link_libraries(semloc_depth
  PUBLIC semloc::core
  PRIVATE Eigen3::Eigen opencv_core opencv_imgproc opencv_ximgproc)
semloc_precompile(semloc_depth)
