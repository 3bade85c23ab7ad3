#pragma once
// Scoped flush-to-zero: the density's far tails decay below 1e-308, and arithmetic on
// subnormal numbers is about 100 times slower on x86. Inside a step, results and inputs below
// 2.2e-308 count as zero (a change of the mass far below one rounding error); the caller's
// floating-point mode is restored on exit.
#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace mfswarm::detail {

class FlushDenormals {
 public:
#if defined(__SSE2__)
  FlushDenormals() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | kFtz | kDaz); }
  ~FlushDenormals() { _mm_setcsr(saved_); }
#else
  FlushDenormals() = default;
#endif
  FlushDenormals(const FlushDenormals&) = delete;
  FlushDenormals& operator=(const FlushDenormals&) = delete;

 private:
#if defined(__SSE2__)
  static constexpr unsigned kFtz = 0x8000;  // MXCSR flush-to-zero
  static constexpr unsigned kDaz = 0x0040;  // MXCSR denormals-are-zero
  unsigned saved_;
#endif
};

}  // namespace mfswarm::detail
