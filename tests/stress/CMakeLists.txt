# The ambiguity oracle on hand-built maps without occlusion (lattices and their symmetries) and
# on the shipped station (Embree, no GL context).
semloc_add_test(stress_test
  SOURCES ambiguity_oracle_test.cpp scene_oracle_test.cpp transforms_test.cpp
  LIBS semloc::stress semloc::scenes semloc::core)
