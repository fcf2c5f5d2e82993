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

# The degradations give the same bytes with every instruction set's loops (core/simd_clones.h):
# one binary against the shipped library, one per instruction set.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND
   CMAKE_SYSTEM_NAME STREQUAL "Linux")
  set(isa_sim_sources "")
  foreach(source degradation.cpp internal/counter_normals.cpp internal/degradation_rows.cpp)
    list(APPEND isa_sim_sources ${SEMLOC_SOURCE_DIR}/sim/${source})
  endforeach()
  get_target_property(isa_sim_options semloc_sim COMPILE_OPTIONS)
  add_executable(degradation_isa_bits_shipped degradation_isa_bits_main.cpp)
  target_link_libraries(degradation_isa_bits_shipped PRIVATE semloc::sim)
  set(isa_binaries "shipped=$<TARGET_FILE:degradation_isa_bits_shipped>")
  foreach(isa baseline v3 v4)
    set(target degradation_isa_bits_${isa})
    add_executable(${target} degradation_isa_bits_main.cpp ${isa_sim_sources})
    target_link_libraries(${target} PRIVATE semloc::core opencv_core opencv_imgproc)
    if(isa_sim_options)
      target_compile_options(${target} PRIVATE ${isa_sim_options})
    endif()
    if(isa STREQUAL "baseline")
      target_compile_definitions(${target} PRIVATE SEMLOC_SIMD_CLONES=)
    else()
      target_compile_definitions(${target} PRIVATE
        "SEMLOC_SIMD_CLONES=__attribute__((target(\"arch=x86-64-${isa}\")))"
        "SEMLOC_ISA_BITS_LEVEL=\"x86-64-${isa}\"")
    endif()
    list(APPEND isa_binaries "${isa}=$<TARGET_FILE:${target}>")
  endforeach()
  add_test(NAME degradation_isa_bits
           COMMAND ${CMAKE_COMMAND} "-DBINARIES=${isa_binaries}"
                   "-DWHAT=the degraded images' bytes"
                   -P ${SEMLOC_SOURCE_DIR}/tests/detection/isa_bits_compare.cmake)
endif()
