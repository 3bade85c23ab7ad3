#pragma once
// MFSWARM_CLONES before a hot function compiles it twice, for AVX2 and for baseline x86-64, and
// picks the version when the program loads (GCC's target_clones, an ifunc). AVX2 without FMA
// rounds every operation as SSE2 does and GCC does not reorder floating-point sums, so both
// versions compute the same bits (checked with h5diff -d 0 on solved tables); elsewhere, and
// under clang (the sanitizer builds), the macro is empty.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define MFSWARM_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define MFSWARM_CLONES
#endif
