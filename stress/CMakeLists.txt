# Stress-testing localization under ambiguity: the ambiguity oracle (which poses a perfect
# detector could not tell apart). On core only so far; the suite runner will sit above harness.
add_library(semloc_stress
  ambiguity_oracle.cpp ambiguity_oracle.h
)
add_library(semloc::stress ALIAS semloc_stress)
target_link_libraries(semloc_stress PUBLIC semloc::core Eigen3::Eigen)
