semloc_add_test(sim_test
  SOURCES
    assimp_models_test.cpp
    ground_truth_test.cpp
    renderer_test.cpp
    station_test.cpp
    test_scenes.cpp test_scenes.h
    view_layout_test.cpp
    world_test.cpp
  LIBS semloc::sim opencv_core
  LABELS gl)
