// The dispatch of vector_math.hpp and its SSE2 kernels (also the tails of the wider ones: a last
// odd value runs in a padded pair).
#include "vector_math.hpp"

#include <emmintrin.h>
#include <sleef.h>

namespace mfswarm::detail {
namespace {

using Kernel = int (*)(const double*, double*, int);
using Vec = __m128d (*)(__m128d);

template <Vec f>
void sse2_tail(const double* in, double* out, int j, int n) {
  for (; j + 2 <= n; j += 2) _mm_storeu_pd(out + j, f(_mm_loadu_pd(in + j)));
  if (j < n) {
    alignas(16) double one[2] = {in[j], in[j]};
    _mm_store_pd(one, f(_mm_load_pd(one)));
    out[j] = one[0];
  }
}

template <Vec f>
void apply(const double* in, double* out, int n, VecIsa isa, Kernel avx, Kernel avx512) {
  int j = 0;
  if (isa == VecIsa::avx512) {
    j = avx512(in, out, n);
  } else if (isa == VecIsa::avx) {
    j = avx(in, out, n);
  }
  sse2_tail<f>(in, out, j, n);
}

__m128d log_sse2(__m128d v) { return Sleef_cinz_logd2_u10sse2(v); }
__m128d log1p_sse2(__m128d v) { return Sleef_cinz_log1pd2_u10sse2(v); }
__m128d exp_sse2(__m128d v) { return Sleef_cinz_expd2_u10sse2(v); }

}  // namespace

bool vec_isa_supported(VecIsa isa) {
  switch (isa) {
    case VecIsa::avx512:
      return __builtin_cpu_supports("avx512f");
    case VecIsa::avx:
      return __builtin_cpu_supports("avx");
    case VecIsa::sse2:
      break;
  }
  return true;
}

VecIsa best_vec_isa() {
  static const VecIsa best = vec_isa_supported(VecIsa::avx512) ? VecIsa::avx512
                             : vec_isa_supported(VecIsa::avx)  ? VecIsa::avx
                                                               : VecIsa::sse2;
  return best;
}

void vec_log(const double* in, double* out, int n, VecIsa isa) {
  apply<log_sse2>(in, out, n, isa, log_avx, log_avx512);
}
void vec_log1p(const double* in, double* out, int n, VecIsa isa) {
  apply<log1p_sse2>(in, out, n, isa, log1p_avx, log1p_avx512);
}
void vec_exp(const double* in, double* out, int n, VecIsa isa) {
  apply<exp_sse2>(in, out, n, isa, exp_avx, exp_avx512);
}

void vec_sincospi(const double* in, double* s, double* c, int n, VecIsa isa) {
  int j = isa == VecIsa::avx512 ? sincospi_avx512(in, s, c, n)
          : isa == VecIsa::avx  ? sincospi_avx(in, s, c, n)
                                : 0;
  for (; j < n; j += 2) {
    alignas(16) double two[2] = {in[j], j + 1 < n ? in[j + 1] : in[j]}, ss[2], cc[2];
    const Sleef___m128d_2 sc = Sleef_cinz_sincospid2_u05sse2(_mm_load_pd(two));
    _mm_store_pd(ss, sc.x);
    _mm_store_pd(cc, sc.y);
    s[j] = ss[0];
    c[j] = cc[0];
    if (j + 1 < n) {
      s[j + 1] = ss[1];
      c[j + 1] = cc[1];
    }
  }
}

}  // namespace mfswarm::detail
