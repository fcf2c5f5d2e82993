# The harness: jobs that drive the simulator and write results (datasets; closed-loop runs and
# sweeps come with later issues).
add_library(semloc_harness
  dataset_job.cpp dataset_job.h
  closed_loop.cpp closed_loop.h
  floor_plan_builder.cpp floor_plan_builder.h
  report.cpp report.h
  detect_eval.cpp detect_eval.h
  templates.cpp templates.h
)
add_library(semloc::harness ALIAS semloc_harness)
target_link_libraries(semloc_harness
  PUBLIC semloc::core semloc::scenes semloc::localization semloc::detection
  PRIVATE semloc::sim opencv_core opencv_imgproc opencv_imgcodecs)
