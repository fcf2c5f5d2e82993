add_library(semloc_scenes
  mesh.cpp mesh.h
  scene.cpp scene.h
)
add_library(semloc::scenes ALIAS semloc_scenes)
target_link_libraries(semloc_scenes
  PUBLIC semloc::core
  PRIVATE yaml-cpp assimp::assimp opencv_core opencv_imgcodecs opencv_imgproc)
target_compile_definitions(semloc_scenes PUBLIC SEMLOC_SOURCE_DIR="${SEMLOC_SOURCE_DIR}")

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/generator/CMakeLists.txt)
  add_subdirectory(generator)
endif()
