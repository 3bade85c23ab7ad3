// The avx512 kernels of vector_math.hpp. This file alone is compiled for avx512f (-mavx512f), and
// it includes no C++ library header, so no inline function built for avx512f can be merged into
// code that runs on CPUs without it; vector_math.cpp calls these only when the CPU has avx512f.
#include <immintrin.h>
#include <sleef.h>

#include "vector_math.hpp"

namespace mfswarm::detail {

int log_avx512(const double* in, double* out, int n) {
  const int m = n - n % 8;
  for (int j = 0; j < m; j += 8)
    _mm512_storeu_pd(out + j, Sleef_cinz_logd8_u10avx512fnofma(_mm512_loadu_pd(in + j)));
  return m;
}

int log1p_avx512(const double* in, double* out, int n) {
  const int m = n - n % 8;
  for (int j = 0; j < m; j += 8)
    _mm512_storeu_pd(out + j, Sleef_cinz_log1pd8_u10avx512fnofma(_mm512_loadu_pd(in + j)));
  return m;
}

int exp_avx512(const double* in, double* out, int n) {
  const int m = n - n % 8;
  for (int j = 0; j < m; j += 8)
    _mm512_storeu_pd(out + j, Sleef_cinz_expd8_u10avx512fnofma(_mm512_loadu_pd(in + j)));
  return m;
}

int sincospi_avx512(const double* in, double* s, double* c, int n) {
  const int m = n - n % 8;
  for (int j = 0; j < m; j += 8) {
    const Sleef___m512d_2 sc = Sleef_cinz_sincospid8_u05avx512fnofma(_mm512_loadu_pd(in + j));
    _mm512_storeu_pd(s + j, sc.x);
    _mm512_storeu_pd(c + j, sc.y);
  }
  return m;
}

}  // namespace mfswarm::detail
