// The kernels of one vector extension, included by vector_math_avx.cpp and vector_math_avx512.cpp
// with MFSWARM_VEC_* naming the extension's type, lane count, load/store and SLEEF suffixes.
namespace mfswarm::detail {

#define MFSWARM_UNARY(fn, sleef)                                                        \
  int fn(const double* in, double* out, int n) {                                        \
    const int m = n - n % MFSWARM_VEC_LANES;                                            \
    for (int j = 0; j < m; j += MFSWARM_VEC_LANES)                                      \
      MFSWARM_VEC_STORE(out + j, sleef(MFSWARM_VEC_LOAD(in + j)));                      \
    return m;                                                                           \
  }
MFSWARM_UNARY(MFSWARM_VEC_NAME(log), MFSWARM_VEC_SLEEF(log, u10))
MFSWARM_UNARY(MFSWARM_VEC_NAME(log1p), MFSWARM_VEC_SLEEF(log1p, u10))
MFSWARM_UNARY(MFSWARM_VEC_NAME(exp), MFSWARM_VEC_SLEEF(exp, u10))
#undef MFSWARM_UNARY

int MFSWARM_VEC_NAME(sincospi)(const double* in, double* s, double* c, int n) {
  const int m = n - n % MFSWARM_VEC_LANES;
  for (int j = 0; j < m; j += MFSWARM_VEC_LANES) {
    const auto sc = MFSWARM_VEC_SLEEF(sincospi, u05)(MFSWARM_VEC_LOAD(in + j));
    MFSWARM_VEC_STORE(s + j, sc.x);
    MFSWARM_VEC_STORE(c + j, sc.y);
  }
  return m;
}

}  // namespace mfswarm::detail
