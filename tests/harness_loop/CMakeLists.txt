# Closed loop (issue 5 Build 4): `semloc run` end to end in CI. Loop tests render, hence "gl";
# bad-input tests stop before any rendering.
semloc_add_test(harness_loop_test
  SOURCES closed_loop_test.cpp localizer_modes_test.cpp
  LIBS semloc::harness semloc::cli semloc::localization semloc::scenes semloc::core
  LABELS gl)
semloc_add_test(harness_loop_visibility_test
  SOURCES visibility_test.cpp
  LIBS semloc::harness semloc::sim semloc::localization semloc::scenes semloc::core
  LABELS gl)
semloc_add_test(harness_loop_input_test
  SOURCES bad_input_test.cpp floor_plan_builder_test.cpp
  LIBS semloc::harness semloc::cli semloc::localization semloc::scenes semloc::core)
semloc_add_test(harness_loop_kidnap_test
  SOURCES kidnap_test.cpp
  LIBS semloc::harness semloc::localization semloc::scenes semloc::core
  LABELS gl)
