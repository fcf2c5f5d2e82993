add_library(semloc_scenes
  mesh.cpp mesh.h
  scene.cpp scene.h
  field_reader.cpp field_reader.h
  internal/mesh_checks.cpp internal/mesh_checks.h
  internal/scene_emitter.cpp
  internal/scene_parser.cpp internal/scene_parser.h
  internal/scene_parser_appearance.cpp
  internal/scene_parser_geometry.cpp
  internal/scene_parser_robot.cpp
  internal/scene_parser_camera.cpp
  internal/scene_parser_sensors.cpp
  yaml_tree.cpp yaml_tree.h
)
add_library(semloc::scenes ALIAS semloc_scenes)
target_link_libraries(semloc_scenes
  PUBLIC semloc::core
  PRIVATE yaml-cpp assimp::assimp opencv_core opencv_imgcodecs opencv_imgproc)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/generator/CMakeLists.txt)
  add_subdirectory(generator)
endif()
semloc_precompile(semloc_scenes)
