# Procedural asset generator: builds the meshes and textures shipped in scenes/assets/.
# Run `semloc-make-assets scenes/assets` to regenerate them (see scenes/assets/README.md).
add_library(semloc_scenes_generator STATIC
  asset.cpp asset.h
  assets.cpp assets.h
  mesh_builder.cpp mesh_builder.h
  office_assets.cpp
  office_textures.cpp
  paint.cpp paint.h
  shapes.cpp shapes.h
  station_assets.cpp
  station_textures.cpp
  texture_sets.h
  textures.cpp textures.h
)
add_library(semloc::scenes_generator ALIAS semloc_scenes_generator)
target_link_libraries(semloc_scenes_generator
  PUBLIC semloc::core Eigen3::Eigen opencv_core
  PRIVATE opencv_imgproc opencv_imgcodecs)

add_executable(semloc-make-assets main.cpp)
target_link_libraries(semloc-make-assets PRIVATE semloc_scenes_generator)
semloc_precompile(semloc_scenes_generator)
