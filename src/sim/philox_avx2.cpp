// Random123's Philox4x32-10 on eight counters at once with AVX2 integer instructions (compiled
// with -mavx2 alone, no C++ library header; see vector_math_avx.cpp). Integer arithmetic only, so
// each word equals r123::Philox4x32's for the same counter and key (philox_block_test checks it).
#include <immintrin.h>

#include "philox_block.hpp"

namespace mfswarm::detail {
namespace {

// The high and low words of the 32 x 32 -> 64-bit products a * m, lane by lane.
inline void mulhilo(__m256i a, __m256i m, __m256i& hi, __m256i& lo) {
  const __m256i even = _mm256_mul_epu32(a, m);                        // lanes 0, 2, 4, 6
  const __m256i odd = _mm256_mul_epu32(_mm256_srli_epi64(a, 32), m);  // lanes 1, 3, 5, 7
  lo = _mm256_blend_epi32(even, _mm256_slli_epi64(odd, 32), 0xAA);
  hi = _mm256_blend_epi32(_mm256_srli_epi64(even, 32), odd, 0xAA);
}

}  // namespace

int philox_avx2(const PhiloxBlock& b, int count, uint32_t* w0, uint32_t* w1, uint32_t* w2,
                uint32_t* w3) {
  const int m = count - count % 8;
  const __m256i m0 = _mm256_set1_epi32(static_cast<int>(kPhiloxM0));
  const __m256i m1 = _mm256_set1_epi32(static_cast<int>(kPhiloxM1));
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (int q = 0; q < m; q += 8) {
    __m256i c0 = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(b.first + q)), lane);
    __m256i c1 = _mm256_set1_epi32(static_cast<int>(b.c1));
    __m256i c2 = _mm256_set1_epi32(static_cast<int>(b.c2));
    __m256i c3 = _mm256_set1_epi32(static_cast<int>(b.c3));
    uint32_t k0 = b.k0, k1 = b.k1;
    for (int r = 0; r < 10; ++r) {
      if (r > 0) {
        k0 += kPhiloxW0;
        k1 += kPhiloxW1;
      }
      __m256i hi0, lo0, hi1, lo1;
      mulhilo(c0, m0, hi0, lo0);
      mulhilo(c2, m1, hi1, lo1);
      c0 = _mm256_xor_si256(_mm256_xor_si256(hi1, c1), _mm256_set1_epi32(static_cast<int>(k0)));
      c1 = lo1;
      c2 = _mm256_xor_si256(_mm256_xor_si256(hi0, c3), _mm256_set1_epi32(static_cast<int>(k1)));
      c3 = lo0;
    }
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(w0 + q), c0);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(w1 + q), c1);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(w2 + q), c2);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(w3 + q), c3);
  }
  return m;
}

}  // namespace mfswarm::detail
