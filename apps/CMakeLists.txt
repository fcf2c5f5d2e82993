# The command line as a library (so tests can run it in-process and check exit codes and
# messages) and the thin `semloc` binary.
add_library(semloc_cli
  cli.cpp cli.h
)
add_library(semloc::cli ALIAS semloc_cli)
target_link_libraries(semloc_cli
  PUBLIC semloc::core
  PRIVATE semloc::scenes semloc::sim semloc::harness CLI11::CLI11)
# `semloc run` without a scene runs the shipped station, found in the source tree it was built
# from.
target_compile_definitions(semloc_cli PRIVATE SEMLOC_VERSION="${PROJECT_VERSION}"
  SEMLOC_SOURCE_DIR="${SEMLOC_SOURCE_DIR}")

add_executable(semloc main.cpp)
target_link_libraries(semloc PRIVATE semloc::cli)
