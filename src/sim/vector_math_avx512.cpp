// The avx512 kernels of vector_math.hpp. This file alone is compiled for avx512f (-mavx512f,
// CMakeLists), and it includes no C++ library header, so no inline function built for avx512f can
// be merged into code that runs on CPUs without it; vector_math.cpp calls these only when the CPU
// has avx512f.
#include <immintrin.h>
#include <sleef.h>

#include "vector_math.hpp"

#define MFSWARM_VEC_LANES 8
#define MFSWARM_VEC_LOAD _mm512_loadu_pd
#define MFSWARM_VEC_STORE _mm512_storeu_pd
#define MFSWARM_VEC_NAME(f) f##_avx512
#define MFSWARM_VEC_SLEEF(f, u) Sleef_cinz_##f##d8_##u##avx512fnofma
#include "vector_math_kernels.inc"
