// The avx kernels of vector_math.hpp. This file alone is compiled for avx (-mavx, CMakeLists), and
// it includes no C++ library header, so no inline function built for avx can be merged into code
// that runs on CPUs without it; vector_math.cpp calls these only when the CPU has avx.
#include <immintrin.h>
#include <sleef.h>

#include "vector_math.hpp"

namespace mfswarm::detail {

int log_avx(const double* in, double* out, int n) {
  const int m = n - n % 4;
  for (int j = 0; j < m; j += 4)
    _mm256_storeu_pd(out + j, Sleef_cinz_logd4_u10avx(_mm256_loadu_pd(in + j)));
  return m;
}

int log1p_avx(const double* in, double* out, int n) {
  const int m = n - n % 4;
  for (int j = 0; j < m; j += 4)
    _mm256_storeu_pd(out + j, Sleef_cinz_log1pd4_u10avx(_mm256_loadu_pd(in + j)));
  return m;
}

int exp_avx(const double* in, double* out, int n) {
  const int m = n - n % 4;
  for (int j = 0; j < m; j += 4)
    _mm256_storeu_pd(out + j, Sleef_cinz_expd4_u10avx(_mm256_loadu_pd(in + j)));
  return m;
}

int sincospi_avx(const double* in, double* s, double* c, int n) {
  const int m = n - n % 4;
  for (int j = 0; j < m; j += 4) {
    const Sleef___m256d_2 sc = Sleef_cinz_sincospid4_u05avx(_mm256_loadu_pd(in + j));
    _mm256_storeu_pd(s + j, sc.x);
    _mm256_storeu_pd(c + j, sc.y);
  }
  return m;
}

}  // namespace mfswarm::detail
