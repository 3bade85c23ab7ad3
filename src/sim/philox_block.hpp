#pragma once
// Philox4x32-10 words of many consecutive counters at once (a block of UAVs' draws): the counters
// (first + q, c1, c2, c3) for q < count under the key (k0, k1), as Rng::bits makes them one by
// one, on AVX2 when the CPU has it (eight counters a pass), else with Random123's scalar code.
// The words are the same either way. Not part of the public API; no C++ library header here, as
// philox_avx2.cpp (built for AVX2) includes it.
#include <stdint.h>  // not <cstdint>: see above

namespace mfswarm::detail {

inline constexpr uint32_t kPhiloxM0 = 0xD2511F53u, kPhiloxM1 = 0xCD9E8D57u;  // multipliers
inline constexpr uint32_t kPhiloxW0 = 0x9E3779B9u, kPhiloxW1 = 0xBB67AE85u;  // key bumps

struct PhiloxBlock {
  uint32_t k0 = 0, k1 = 0;          // key
  uint32_t first = 0;               // counter word 0 of the first draw
  uint32_t c1 = 0, c2 = 0, c3 = 0;  // counter words 1..3 of every draw
};

// w0[q] .. w3[q]: the four words of counter q (q < count); `wide` false forces the scalar code.
void philox_block(const PhiloxBlock& b, int count, uint32_t* w0, uint32_t* w1, uint32_t* w2,
                  uint32_t* w3, bool wide = true);

// The AVX2 pass over the first count - count % 8 counters; returns how many it did.
int philox_avx2(const PhiloxBlock& b, int count, uint32_t* w0, uint32_t* w1, uint32_t* w2,
                uint32_t* w3);

}  // namespace mfswarm::detail
