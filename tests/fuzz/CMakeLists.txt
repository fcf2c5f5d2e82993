semloc_add_test(fuzz_input_test
  SOURCES fuzz_input_test.cpp
  LIBS semloc_fuzz_input)
