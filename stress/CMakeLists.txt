# Stress-testing localization under ambiguity: the ambiguity oracle (which poses a perfect
# detector could not tell apart), on core alone, and its adapter to a scene (the floor plan's
# free cells, Embree lines of sight against the renderer's geometry); scene transforms; suite
# files, their runner, results, JUnit report and shard merging.
add_library(semloc_stress
  ambiguity_oracle.cpp ambiguity_oracle.h
  failure_search.cpp failure_search.h
  internal/pictures.cpp internal/pictures.h
  results_table.cpp results_table.h
  run_metrics.cpp run_metrics.h
  scene_oracle.cpp scene_oracle.h
  stress_report.cpp stress_report.h
  stress_runner.cpp stress_runner.h
  suite.cpp suite.h
  transform_registry.cpp transform_registry.h
  transforms.cpp transforms.h
)
add_library(semloc::stress ALIAS semloc_stress)
target_link_libraries(semloc_stress
  PUBLIC semloc::core semloc::scenes semloc::harness semloc::detection Eigen3::Eigen
  PRIVATE semloc::sim semloc::localization opencv_core opencv_imgproc opencv_imgcodecs
          nlohmann_json::nlohmann_json)
