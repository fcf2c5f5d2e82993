semloc_add_test(sim_laser_test
  SOURCES
    box_room.cpp box_room.h
    collision_world_test.cpp
    laser_model_test.cpp
    laser_scanner_test.cpp
    laser_scene_test.cpp
    pcd_io_test.cpp
  LIBS semloc::sim PkgConfig::BULLET pcl_common pcl_io)
# Camera against laser needs an OSMesa context.
semloc_add_test(sim_laser_gl_test
  SOURCES camera_vs_laser_test.cpp
  LIBS semloc::sim
  LABELS gl)
