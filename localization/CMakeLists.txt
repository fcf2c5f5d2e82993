# Particle filter (seed 000), grid localizer (seed 001), floor plan, pose metrics. Consumes core
# types only (never sim/ or detection/), so it runs on recorded data and real robots.
add_library(semloc_localization
  floor_plan.cpp floor_plan.h
  grid_localizer.cpp grid_localizer.h
  internal/fast_math.h
  metrics.cpp metrics.h
  particle_filter.cpp particle_filter.h
)
add_library(semloc::localization ALIAS semloc_localization)
target_link_libraries(semloc_localization PUBLIC semloc::core Eigen3::Eigen)
# The particle filter's per-candidate bearing loop and the grid localizer's heading windows
# vectorise only if GCC may if-convert floating-point selects, which trapping math forbids;
# nothing here uses FP exceptions.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(particle_filter.cpp grid_localizer.cpp
                              PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
endif()
