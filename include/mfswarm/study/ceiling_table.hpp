#pragma once
// The ceiling map as the table of its file (io/ceiling_file.hpp): names, coordinates and the
// ceiling's columns per cell (NaN where a cell has none). `mfswarm ceiling` writes it, and the
// Python module's ceiling() reads the same file image.
#include <vector>

#include "mfswarm/io/ceiling_file.hpp"
#include "mfswarm/study/ceiling_map.hpp"

namespace mfswarm::study {

io::CeilingTable ceiling_table(const SweepSpec& spec, const std::vector<CeilingCell>& cells);

}  // namespace mfswarm::study
