semloc_add_test(localization_test
  SOURCES
    floor_plan_test.cpp
    grid_localizer_test.cpp
    metrics_test.cpp
    particle_filter_test.cpp
  LIBS semloc::localization semloc::scenes)
