#pragma once
// Element-wise log, log1p, exp and sincospi over arrays with SLEEF's deterministic kernels (the
// "cinz" ones: no FMA, the same bits on every vector extension), on the widest extension the CPU
// has: AVX-512 (8 lanes), AVX (4) or the x86-64 baseline SSE2 (2). Because every extension gives
// the same bits, the data do not depend on the machine's vector unit (vector_math_test checks it
// on the extensions the machine has). Not part of the public API.
namespace mfswarm::detail {

enum class VecIsa { sse2, avx, avx512 };

// The widest extension this CPU runs (checked once).
VecIsa best_vec_isa();
// Whether this CPU runs `isa`.
bool vec_isa_supported(VecIsa isa);

// out[j] = f(in[j]) for j < n; in and out may be the same array.
void vec_log(const double* in, double* out, int n, VecIsa isa);
void vec_log1p(const double* in, double* out, int n, VecIsa isa);
void vec_exp(const double* in, double* out, int n, VecIsa isa);
// s[j], c[j] = sin(pi in[j]), cos(pi in[j]) (0.5-ulp kernels).
void vec_sincospi(const double* in, double* s, double* c, int n, VecIsa isa);

// The kernels of one extension over the first n - n % lanes values; they return how many they
// did (vector_math_avx.cpp, vector_math_avx512.cpp: compiled for that extension alone).
int log_avx(const double* in, double* out, int n);
int log1p_avx(const double* in, double* out, int n);
int exp_avx(const double* in, double* out, int n);
int sincospi_avx(const double* in, double* s, double* c, int n);
int log_avx512(const double* in, double* out, int n);
int log1p_avx512(const double* in, double* out, int n);
int exp_avx512(const double* in, double* out, int n);
int sincospi_avx512(const double* in, double* s, double* c, int n);

}  // namespace mfswarm::detail
