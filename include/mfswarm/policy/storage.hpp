#pragma once
// How a PolicyTable is stored: the precision of its per-level fields and which time levels are
// kept. A plane table at the solver's resolution is far too large to keep (Δx = 1 m on 300 m x
// 300 m with 801 levels: 5.2 GB of doubles), so the plane is stored in single precision and,
// where that is still over budget, on every k-th time level; the sampler interpolates linearly in
// time between the kept levels. The line is stored exactly (double, every level).
#include <cstddef>
#include <vector>

#include "mfswarm/policy/policy_table.hpp"

namespace mfswarm {

struct PolicyStorage {
  bool single_precision = false;  // float32 for velocity, grad_psi, flock_q, flock_s, density,
                                  // value; expected_rate and collision_fraction stay double
  int time_stride = 1;            // keep the time levels 0, k, 2k, ..., nt - 1 (k divides nt - 1)
};

// Uncompressed bytes of the stored per-level fields [B]; the file is at most this plus a few
// kilobytes (compression only makes it smaller).
constexpr std::size_t kPolicyFieldBudget = 190'000'000;

// The stored per-level fields' uncompressed size [B] under `storage`.
std::size_t stored_field_bytes(const PolicyTable& table, const PolicyStorage& storage);

// mfswarm's rule: the line exactly; the plane in single precision, every level while the fields
// fit kPolicyFieldBudget, else the smallest stride dividing nt - 1 that fits (nt - 1 at worst,
// keeping only the first and last levels).
PolicyStorage storage_for(const PolicyTable& table);

// The table on the time levels 0, k, 2k, ..., nt - 1 (k = stride must divide nt - 1); the report,
// constants and expected rate are copied.
PolicyTable subsample_time(const PolicyTable& table, int stride);

// True when every value of `field` is finite and within float's range, so that single precision
// can store it; a field that does not is stored in double (the file says which, per dataset).
// The scan is split over `threads` threads.
bool fits_float(const std::vector<double>& field, int threads = 1);

// The table exactly as a file written with `storage` reads back: subsampled, and each stored
// per-level value rounded to the nearest float where single_precision is set.
PolicyTable as_stored(const PolicyTable& table, const PolicyStorage& storage);

}  // namespace mfswarm
