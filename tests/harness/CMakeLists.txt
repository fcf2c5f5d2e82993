# Dataset writer, reader and `semloc dataset` (issue 3 item 6). Every test renders, hence "gl".
semloc_add_test(harness_test
  SOURCES dataset_test.cpp
  LIBS semloc::harness semloc::cli semloc::sim semloc::scenes semloc::core
  LABELS gl)
# The "killed part-way" test runs the real binary in a child process.
target_compile_definitions(harness_test PRIVATE SEMLOC_BINARY="$<TARGET_FILE:semloc>")
add_dependencies(harness_test semloc)

semloc_add_test(harness_settings_test
  SOURCES detector_settings_test.cpp
  LIBS semloc::harness semloc::scenes semloc::core)
