semloc_add_test(sim_motion_test
  SOURCES
    odometry_test.cpp
    robot_test.cpp
    scene_keys_test.cpp
    settling_test.cpp
  LIBS semloc::sim)
