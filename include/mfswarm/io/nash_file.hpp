#pragma once
// The file of `mfswarm nash` (kind "nash"; layout in docs/outputs.md): one value per swarm size
// under dimension `size`, the per-replication rows over (size, replication, quantity), and the
// fits of ε(N) against N as root attributes.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "mfswarm/io/ceiling_file.hpp"
#include "mfswarm/io/provenance.hpp"

namespace mfswarm::io {

struct SizeCount {
  std::string name, description;
  std::vector<std::int64_t> values;  // per size
};
struct NashTable {
  std::vector<std::int64_t> sizes;  // N
  std::vector<SizeCount> counts;    // integer columns (replications, deviators)
  std::vector<CellColumn> columns;  // one value per size
  // Per-replication rows: sizes x replications x quantities, NaN where a size has fewer.
  std::vector<std::string> quantities;
  std::vector<double> rows;
  std::string rows_units, rows_description;
  std::vector<std::pair<std::string, double>> attributes;  // root attributes
};

// A nash file's content into its empty root `root`: provenance (kind "nash"), the root
// attributes, then the data.
void write_nash_file(const h5::Group& root, const NashTable& t, const Provenance& prov);

// Writes `t` atomically at `path` (write_nash_file).
void save_nash_file(const std::string& path, const NashTable& t, const Provenance& prov);

}  // namespace mfswarm::io
