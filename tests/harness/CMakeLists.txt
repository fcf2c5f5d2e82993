# Without a GL context: detector settings files, the floor plan builder and the closed loop on
# frames made up in the test (a FrameSource of its own).
semloc_add_test(harness_test
  SOURCES
    detector_settings_test.cpp
    floor_plan_builder_test.cpp
    frame_prefetcher_test.cpp
    html_report_test.cpp
    loop_on_fake_frames_test.cpp
    office_clutter_test.cpp
    output_folder_test.cpp
    serial_worker_test.cpp
  LIBS semloc::harness semloc::scenes semloc::sim semloc::localization semloc::core)
# Rendering jobs: datasets (and `semloc dataset`), detect-eval on the station, the closed loop
# live and on a replay, kidnapping, the grid localizer, visibility against the renderer.
semloc_add_test(harness_gl_test
  SOURCES
    camera_dataset_test.cpp
    closed_loop_test.cpp
    coco_dataset_test.cpp
    dataset_test.cpp
    detect_eval_test.cpp
    feature_training_test.cpp
    kidnap_test.cpp
    live_replay_test.cpp
    localizer_modes_test.cpp
    multimodal_eval_test.cpp
    multimodal_views_test.cpp
    sr_eval_test.cpp
    visibility_test.cpp
  LIBS semloc::harness semloc::cli semloc::sim semloc::localization semloc::scenes
       semloc::recognition semloc::multimodal semloc::core nlohmann_json::nlohmann_json
  LABELS gl)
# The "killed part-way" dataset test runs the real binary in a child process.
target_compile_definitions(harness_gl_test PRIVATE SEMLOC_BINARY="$<TARGET_FILE:semloc>")
add_dependencies(harness_gl_test semloc)
