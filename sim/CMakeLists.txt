add_library(semloc_sim
  collision_world.cpp collision_world.h
  degradation.cpp degradation.h
  episode.cpp episode.h
  ground_truth.cpp ground_truth.h
  internal/atlas_resampling.cpp internal/atlas_resampling.h
  internal/counter_normals.cpp internal/counter_normals.h
  internal/frustum.cpp internal/frustum.h
  internal/gl.h
  internal/gl_context.cpp internal/gl_context.h
  internal/gl_programs.cpp internal/gl_programs.h
  internal/gpu_world.cpp internal/gpu_world.h
  internal/physics_scene.cpp internal/physics_scene.h
  internal/view_atlas.cpp internal/view_atlas.h
  internal/view_layout.cpp internal/view_layout.h
  laser.cpp laser.h
  odometry.cpp odometry.h
  ray_caster.cpp ray_caster.h
  renderer.cpp renderer.h
  robot.cpp robot.h
  settling.cpp settling.h
  simulator.cpp simulator.h
  world.cpp world.h
)
add_library(semloc::sim ALIAS semloc_sim)
target_link_libraries(semloc_sim
  PUBLIC semloc::core semloc::scenes
  PRIVATE PkgConfig::OSMESA PkgConfig::BULLET opencv_core opencv_imgproc Threads::Threads embree)
semloc_precompile(semloc_sim)
