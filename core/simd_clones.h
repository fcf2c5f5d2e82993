#pragma once

// SEMLOC_SIMD_CLONES before a function definition compiles it for AVX-512, AVX2 + FMA and
// baseline x86-64, picked at load time (GCC function multi-versioning); elsewhere it is empty.
// A target that uses it is compiled without FMA contraction (-ffp-contract=off), so every
// version rounds each lane as the baseline does and gives the same bits on every CPU (the
// *_isa_bits tests build one binary per instruction set and compare).
// A build may define SEMLOC_SIMD_CLONES itself (the isa_bits tests: one ISA per binary).
#ifndef SEMLOC_SIMD_CLONES
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define SEMLOC_SIMD_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define SEMLOC_SIMD_CLONES
#endif
#endif
