# The ambiguity oracle on hand-built maps without occlusion (lattices and their symmetries).
semloc_add_test(stress_test
  SOURCES ambiguity_oracle_test.cpp
  LIBS semloc::stress semloc::core)
