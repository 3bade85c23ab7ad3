#pragma once
// Pieces of the step shared between its source files (not part of the public API).
#include <cstdint>

#include "mfswarm/sim/step.hpp"
#include "philox_block.hpp"

namespace mfswarm::detail {

// The channel draw of UAVs [i0, i1) at t_k, k = st.step (i0 even): LOS state, rate and, for
// `local` control on the large-scale rate, rate_ls. Returns the UAVs with a non-finite or
// non-positive rate (channel_draw.cpp).
std::int64_t draw_channel(const StepParams& p, const Rng& rng, const UserLinks& users,
                          SwarmState& st, int i0, int i1);

// The block of Rng::bits(a, k, purpose) for consecutive a (set `first`), under rng's key.
inline PhiloxBlock philox_block_of(const Rng& rng, std::uint32_t k, Purpose purpose) {
  PhiloxBlock b;
  b.k0 = rng.key()[0];
  b.k1 = rng.key()[1];
  b.c1 = k;
  b.c2 = static_cast<std::uint32_t>(purpose);
  return b;
}

// Standard normals z[2q], z[2q + 1] (q < pairs) of the Box–Muller pair of counter m0 + q at step
// k for `purpose`: Rng::normal2's construction with SLEEF's sincospi and log for libm's (so a last
// bit may differ from normal2's) (normal_draw.cpp).
void draw_normals(const Rng& rng, std::uint32_t k, Purpose purpose, std::uint32_t m0, int pairs,
                  double* z);

// The median of v[0, n) (the middle order statistic, or the mean of the two middle ones for even
// n), selected on `pool`; m was allocated for n (median_select.cpp).
double median(const double* v, int n, SlabPool* pool, MedianScratch& m);

}  // namespace mfswarm::detail
