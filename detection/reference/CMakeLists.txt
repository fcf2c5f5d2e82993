# Seed 000 eq. 1-4 as written (loops, double precision): the oracle of tests/detection and the
# baseline of bench/detection_bench. Not shipped. Default floating-point options, unlike
# detection/'s: the tests compare it with the fast detector within tolerances, not bit for bit.
add_library(semloc_detection_reference
  random_images.h
  reference_detector.cpp reference_detector.h
)
add_library(semloc::detection_reference ALIAS semloc_detection_reference)
target_link_libraries(semloc_detection_reference PUBLIC semloc::detection semloc::core)
semloc_precompile(semloc_detection_reference)
