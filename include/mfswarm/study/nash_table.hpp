#pragma once
// The ε-Nash result as the table of its file (io/nash_file.hpp): one column per quantity and
// size, the per-replication rows and the fits as root attributes. `mfswarm nash` writes it, and
// the Python module's nash() reads the same file image.
#include "mfswarm/io/nash_file.hpp"
#include "mfswarm/study/nash.hpp"

namespace mfswarm::study {

io::NashTable nash_table(const NashResult& r);

}  // namespace mfswarm::study
