# The harness: the jobs that drive the simulator and write results (datasets, detector
# evaluation, closed-loop runs) and the reports and settings files they use.
add_library(semloc_harness
  closed_loop.cpp closed_loop.h
  dataset_job.cpp dataset_job.h
  detect_eval.cpp detect_eval.h
  detector_settings.cpp detector_settings.h
  feature_database.cpp feature_database.h
  feature_training.cpp feature_training.h
  features_eval.cpp features_eval.h
  floor_plan_builder.cpp floor_plan_builder.h
  html_report.cpp html_report.h
  internal/detect_eval_picture.cpp internal/detect_eval_picture.h
  internal/frame_prefetcher.cpp internal/frame_prefetcher.h
  internal/locate_picture.cpp internal/locate_picture.h
  internal/loop_localizer.cpp internal/loop_localizer.h
  internal/multimodal_outputs.cpp internal/multimodal_outputs.h
  internal/output_folder.cpp internal/output_folder.h
  internal/serial_worker.cpp internal/serial_worker.h
  internal/multimodal_pipeline.cpp internal/multimodal_pipeline.h
  internal/sr_metrics.cpp internal/sr_metrics.h
  internal/sr_pictures.cpp internal/sr_pictures.h
  internal/timing.h
  locate_job.cpp locate_job.h
  multimodal_eval.cpp multimodal_eval.h
  multimodal_train.cpp multimodal_train.h
  multimodal_views.cpp multimodal_views.h
  office_clutter.cpp office_clutter.h
  loop_outputs.cpp loop_outputs.h
  render_job.cpp render_job.h
  report.cpp report.h
  scene_file.cpp scene_file.h
  shipped_data.cpp shipped_data.h
  sr_eval.cpp sr_eval.h
  templates.cpp templates.h
  validate_job.cpp validate_job.h
)
add_library(semloc::harness ALIAS semloc_harness)
target_link_libraries(semloc_harness
  PUBLIC semloc::core semloc::scenes semloc::localization semloc::detection semloc::recognition
         semloc::depth semloc::multimodal
  PRIVATE semloc::sim opencv_core opencv_imgproc opencv_imgcodecs yaml-cpp
          nlohmann_json::nlohmann_json)
# The shipped scenes are looked for in the source tree after an installed tree.
target_compile_definitions(semloc_harness PRIVATE SEMLOC_SOURCE_DIR="${SEMLOC_SOURCE_DIR}")
target_link_libraries(semloc_harness PRIVATE ${CMAKE_DL_LIBS})
semloc_precompile(semloc_harness)
