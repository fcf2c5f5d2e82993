add_library(semloc_sim
  collision_world.cpp collision_world.h
  degradation.cpp degradation.h
  episode.cpp episode.h
  ground_truth.cpp ground_truth.h
  internal/atlas_resampling.cpp internal/atlas_resampling.h
  internal/counter_normals.cpp internal/counter_normals.h
  internal/degradation_rows.cpp internal/degradation_rows.h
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
# No FMA contraction: the degradations' per-instruction-set loops (core/simd_clones.h) then round
# every lane as the baseline x86-64 version does, so a frame gets the same bytes on every CPU.
# Without errno from maths functions (nothing here reads it), sqrt is one instruction and the
# noise loop vectorises; results are unchanged.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(semloc_sim PRIVATE -ffp-contract=off -fno-math-errno)
endif()
semloc_precompile(semloc_sim)
