#pragma once
// Pieces of the step shared between its source files (not part of the public API).
#include <cstdint>

#include "mfswarm/sim/step.hpp"

namespace mfswarm::detail {

// The channel draw of UAVs [i0, i1) at t_k, k = st.step (i0 even): LOS state, rate and, for
// `local` control on the large-scale rate, rate_ls. Returns the UAVs with a non-finite or
// non-positive rate (channel_draw.cpp).
std::int64_t draw_channel(const StepParams& p, const Rng& rng, const UserLinks& users,
                          SwarmState& st, int i0, int i1);

// The median of v[0, n) (the middle order statistic, or the mean of the two middle ones for even
// n), selected on `pool`; m was allocated for n (median_select.cpp).
double median(const double* v, int n, SlabPool* pool, MedianScratch& m);

}  // namespace mfswarm::detail
