# The command line as a library (so tests can run it in-process and check exit codes and
# messages) and the thin `semloc` binary. One file per subcommand: its flags and their
# conversion to a harness job's options; apps/ includes harness and core only.
add_library(semloc_cli
  cli.cpp cli.h
  command.h
  dataset_command.cpp
  detect_eval_command.cpp
  features_command.cpp
  flags.cpp flags.h
  locate_command.cpp
  multimodal_command.cpp
  render_command.cpp
  run_command.cpp
  sr_eval_command.cpp
  stress_command.cpp
  templates_command.cpp
  validate_command.cpp
)
add_library(semloc::cli ALIAS semloc_cli)
target_link_libraries(semloc_cli
  PUBLIC semloc::core
  PRIVATE semloc::harness semloc::stress CLI11::CLI11)
target_compile_definitions(semloc_cli PRIVATE SEMLOC_VERSION="${PROJECT_VERSION}")

add_executable(semloc main.cpp)
target_link_libraries(semloc PRIVATE semloc::cli)
semloc_precompile(semloc_cli)
