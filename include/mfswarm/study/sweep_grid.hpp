#pragma once
// A sweep's points as a grid, for its index (io/sweep_store.hpp): the variants, the sweep's axes
// with their values and units, and the point of each cell.
#include <vector>

#include "mfswarm/io/sweep_store.hpp"
#include "mfswarm/study/sweep_spec.hpp"

namespace mfswarm::study {

// The axes are the sweep's keys (SweepSpec::keys). An axis holds the values of its points:
// numbers in increasing order, names in the order given. A point of a variant with a key of its
// own is on no cell (find it by point_names). No axes when no point lies on the grid.
io::SweepGrid sweep_grid(const SweepSpec& spec, const std::vector<SweepPoint>& points);

}  // namespace mfswarm::study
