# Flags that are refused before anything renders.
semloc_add_test(apps_test
  SOURCES every_flag_test.cpp features_bad_input_test.cpp multimodal_bad_input_test.cpp
          run_bad_input_test.cpp
          progress_test.cpp sr_eval_bad_input_test.cpp stress_bad_input_test.cpp
  LIBS semloc::cli semloc::recognition semloc::stress semloc::core)
# Every subcommand end to end (renders).
semloc_add_test(apps_gl_test
  SOURCES cli_test.cpp stress_cli_test.cpp
  LIBS semloc::cli semloc::core
  LABELS gl)
