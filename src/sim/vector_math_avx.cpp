// The avx kernels of vector_math.hpp. This file alone is compiled for avx (-mavx, CMakeLists),
// and it includes no C++ library header, so no inline function built for avx can be merged into
// code that runs on CPUs without it; vector_math.cpp calls these only when the CPU has avx.
#include <immintrin.h>
#include <sleef.h>

#include "vector_math.hpp"

#define MFSWARM_VEC_LANES 4
#define MFSWARM_VEC_LOAD _mm256_loadu_pd
#define MFSWARM_VEC_STORE _mm256_storeu_pd
#define MFSWARM_VEC_NAME(f) f##_avx
#define MFSWARM_VEC_SLEEF(f, u) Sleef_cinz_##f##d4_##u##avx
#include "vector_math_kernels.inc"
