# Particle filter (seed 000), grid localizer (seed 001), floor plan, pose metrics. Consumes core
# types only (never sim/ or detection/), so it runs on recorded data and real robots.
add_library(semloc_localization
  bearings.cpp bearings.h
  floor_plan.cpp floor_plan.h
  grid_localizer.cpp grid_localizer.h
  internal/fast_math.h
  metrics.cpp metrics.h
  particle_filter.cpp particle_filter.h
)
add_library(semloc::localization ALIAS semloc_localization)
target_link_libraries(semloc_localization PUBLIC semloc::core Eigen3::Eigen)
