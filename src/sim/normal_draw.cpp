// Standard normals in blocks (draw_normals32: from 32-bit words, two pairs per counter):
// Random123's Box–Muller (r123::boxmuller: the angle uneg11 and the
// radius u01 of one Philox draw, z = sqrt(-2 ln u) (sin, cos)(pi a)) with its sincospi and log
// run over the whole block by vector_math.hpp instead of one libm call each. Each pair depends on
// its own counter only, so a UAV's normals do not depend on the block or slab it falls in.
#include <Random123/uniform.hpp>
#include <algorithm>
#include <cmath>

#include "philox_block.hpp"
#include "sim_internal.hpp"
#include "vector_math.hpp"

namespace mfswarm::detail {

void draw_normals(const Rng& rng, std::uint32_t k, Purpose purpose, std::uint32_t m0, int pairs,
                  double* z) {
  constexpr int kChunk = 128;  // pairs per pass [-]
  alignas(64) double ang[kChunk], rad[kChunk], s[kChunk], c[kChunk];
  alignas(64) std::uint32_t w0[kChunk], w1[kChunk], w2[kChunk], w3[kChunk];
  const VecIsa isa = best_vec_isa();
  PhiloxBlock b = philox_block_of(rng, k, purpose);
  for (int q0 = 0; q0 < pairs; q0 += kChunk) {
    const int len = std::min(kChunk, pairs - q0);
    b.first = m0 + static_cast<std::uint32_t>(q0);
    philox_block(b, len, w0, w1, w2, w3);
    for (int q = 0; q < len; ++q) {
      ang[q] = r123::uneg11<double>((std::uint64_t{w0[q]} << 32) | w1[q]);
      rad[q] = r123::u01<double>((std::uint64_t{w2[q]} << 32) | w3[q]);
    }
    vec_sincospi(ang, s, c, len, isa);
    vec_log(rad, rad, len, isa);
    double* out = z + 2 * q0;
    for (int q = 0; q < len; ++q) {
      const double r = std::sqrt(-2.0 * rad[q]);
      out[2 * q] = s[q] * r;
      out[2 * q + 1] = c[q] * r;
    }
  }
}

void draw_normals32(const Rng& rng, std::uint32_t k, Purpose purpose, std::uint32_t m0, int quads,
                    double* z) {
  constexpr int kChunk = 64;  // counters per pass [-]
  alignas(64) double ang[2 * kChunk], rad[2 * kChunk], s[2 * kChunk], c[2 * kChunk];
  alignas(64) std::uint32_t w[4][kChunk];
  const VecIsa isa = best_vec_isa();
  PhiloxBlock b = philox_block_of(rng, k, purpose);
  for (int q0 = 0; q0 < quads; q0 += kChunk) {
    const int len = std::min(kChunk, quads - q0);
    b.first = m0 + static_cast<std::uint32_t>(q0);
    philox_block(b, len, w[0], w[1], w[2], w[3]);
    // Pair h of counter q: angle (k + 1/2) 2^-31 - 1 in (-1, 1) from word 2h, radius
    // (k + 1/2) 2^-32 in (0, 1) from word 2h + 1.
    for (int q = 0; q < len; ++q)
      for (int h = 0; h < 2; ++h) {
        ang[2 * q + h] = (static_cast<double>(w[2 * h][q]) + 0.5) * 0x1.0p-31 - 1.0;
        rad[2 * q + h] = (static_cast<double>(w[2 * h + 1][q]) + 0.5) * 0x1.0p-32;
      }
    vec_sincospi(ang, s, c, 2 * len, isa);
    vec_log(rad, rad, 2 * len, isa);
    double* out = z + 4 * q0;
    for (int j = 0; j < 2 * len; ++j) {
      const double r = std::sqrt(-2.0 * rad[j]);
      out[2 * j] = s[j] * r;
      out[2 * j + 1] = c[j] * r;
    }
  }
}

}  // namespace mfswarm::detail
