semloc_add_test(sim_degrade_test
  SOURCES
    degradation_test.cpp
    scene_keys_test.cpp
  LIBS semloc::sim)
