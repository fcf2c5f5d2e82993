add_library(semloc_sim
  ground_truth.cpp ground_truth.h
  internal/gl.h
  internal/gl_context.cpp internal/gl_context.h
  internal/view_layout.cpp internal/view_layout.h
  renderer.cpp renderer.h
  simulator.cpp simulator.h
  world.cpp world.h
)
add_library(semloc::sim ALIAS semloc_sim)
target_link_libraries(semloc_sim
  PUBLIC semloc::core semloc::scenes
  PRIVATE PkgConfig::OSMESA opencv_core opencv_imgproc Threads::Threads)
