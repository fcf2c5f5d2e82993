add_library(semloc_sim
  renderer.cpp renderer.h
)
add_library(semloc::sim ALIAS semloc_sim)
target_link_libraries(semloc_sim
  PUBLIC semloc::core semloc::scenes
  PRIVATE PkgConfig::OSMESA opencv_core opencv_imgproc Threads::Threads)
