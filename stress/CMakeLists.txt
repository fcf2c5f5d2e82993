# Stress-testing localization under ambiguity: the ambiguity oracle (which poses a perfect
# detector could not tell apart), on core alone, and its adapter to a scene (the floor plan's
# free cells, Embree lines of sight against the renderer's geometry).
add_library(semloc_stress
  ambiguity_oracle.cpp ambiguity_oracle.h
  scene_oracle.cpp scene_oracle.h
  transforms.cpp transforms.h
)
add_library(semloc::stress ALIAS semloc_stress)
target_link_libraries(semloc_stress
  PUBLIC semloc::core semloc::scenes Eigen3::Eigen
  PRIVATE semloc::harness semloc::sim semloc::localization)
