# Particle filter (seed 000), grid localizer (seed 001), floor plan, pose metrics. Consumes core
# types only (never sim/ or detection/), so it runs on recorded data and real robots.
add_library(semloc_localization
  floor_plan.cpp floor_plan.h
  grid_localizer.cpp grid_localizer.h
  internal/assignment.cpp internal/assignment.h
  internal/fast_likelihood.cpp
  internal/fast_math.h
  internal/format.h
  internal/landmarks_by_class.h
  internal/likelihood.cpp internal/likelihood.h
  internal/likelihood_modes.cpp internal/likelihood_modes.h
  internal/motion.cpp internal/motion.h
  internal/pose_arrays.h
  internal/resampling.cpp internal/resampling.h
  internal/sensor_reset.cpp internal/sensor_reset.h
  internal/visibility.cpp internal/visibility.h
  metrics.cpp metrics.h
  particle_filter.cpp particle_filter.h
  particle_filter_options.cpp particle_filter_options.h
  pose_modes.cpp pose_modes.h
)
add_library(semloc::localization ALIAS semloc_localization)
target_link_libraries(semloc_localization PUBLIC semloc::core Eigen3::Eigen)
# The particle filter's per-candidate bearing loop (internal/fast_likelihood.cpp) and the grid
# localizer's heading windows vectorise only if GCC may if-convert floating-point selects, which
# trapping math forbids; nothing here uses FP exceptions. The filter's other sources take the
# flag too, so every part of it follows the same floating-point rules.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(
    grid_localizer.cpp
    internal/assignment.cpp
    internal/fast_likelihood.cpp
    internal/likelihood.cpp
    internal/likelihood_modes.cpp
    internal/resampling.cpp
    internal/sensor_reset.cpp
    internal/visibility.cpp
    particle_filter.cpp
    pose_modes.cpp
    PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
endif()
semloc_precompile(semloc_localization)
