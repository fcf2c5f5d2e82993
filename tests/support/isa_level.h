#pragma once

// For the *_isa_bits programs (tests/CMakeLists.txt, semloc_add_isa_bits_test): the instruction
// set a binary's loops were compiled for (SEMLOC_ISA_BITS_LEVEL, "" for the shipped and baseline
// builds) and whether this CPU runs it.
#include <cstdio>
#include <cstring>

#ifndef SEMLOC_ISA_BITS_LEVEL
#define SEMLOC_ISA_BITS_LEVEL ""
#endif

namespace semloc::test_support {

// True when this CPU runs the binary's instruction set; otherwise prints why and returns false
// (the program then exits 77, which the comparison counts as skipped).
inline bool CpuRunsIsaLevel() {
  const char* level = SEMLOC_ISA_BITS_LEVEL;
  if (level[0] == '\0') return true;
  __builtin_cpu_init();
  const bool supported = std::strcmp(level, "x86-64-v4") == 0 ? __builtin_cpu_supports("x86-64-v4")
                                                              : __builtin_cpu_supports("x86-64-v3");
  if (!supported) std::printf("CPU lacks %s\n", level);
  return supported;
}

}  // namespace semloc::test_support
