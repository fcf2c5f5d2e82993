# Without a GL context: the robot, odometry, settling, degradations, lasers (Embree) and the
# Bullet collision world.
semloc_add_test(sim_test
  SOURCES
    ../support/box_room.cpp ../support/box_room.h ../support/scene_files.h
    collision_world_test.cpp
    counter_normals_test.cpp
    degradation_keys_test.cpp
    degradation_test.cpp
    laser_scanner_test.cpp
    laser_scene_test.cpp
    odometry_test.cpp
    pcd_io_test.cpp
    robot_keys_test.cpp
    robot_test.cpp
    settling_test.cpp
  LIBS semloc::sim PkgConfig::BULLET pcl_common pcl_io opencv_core)
# The renderer, ground truth, episodes and the camera against the lasers (OSMesa).
semloc_add_test(sim_gl_test
  SOURCES
    ../support/test_scenes.cpp ../support/test_scenes.h
    assimp_models_test.cpp
    camera_vs_laser_test.cpp
    episode_test.cpp
    ground_truth_test.cpp
    perspective_camera_test.cpp
    range_validity_test.cpp
    renderer_test.cpp
    station_test.cpp
    view_layout_test.cpp
    world_test.cpp
  LIBS semloc::sim semloc::depth opencv_core
  LABELS gl)

# The degradations give the same bytes with every instruction set's loops (core/simd_clones.h).
semloc_add_isa_bits_test(degradation_isa_bits
  MAIN degradation_isa_bits_main.cpp
  SHIPPED semloc::sim
  OPTIONS_OF semloc_sim
  WHAT "the degraded images' bytes"
  SOURCES ${SEMLOC_SOURCE_DIR}/sim/degradation.cpp
          ${SEMLOC_SOURCE_DIR}/sim/internal/counter_normals.cpp
          ${SEMLOC_SOURCE_DIR}/sim/internal/degradation_rows.cpp
  LIBS semloc::core opencv_core opencv_imgproc)
