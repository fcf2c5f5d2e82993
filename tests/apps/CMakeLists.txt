semloc_add_test(apps_test
  SOURCES cli_test.cpp
  LIBS semloc::cli semloc::core
  LABELS gl)
