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
  // The sizes the command was asked for; `sizes` is a leading part of them when it was
  // interrupted (root attributes `complete` = 0 and `sizes_requested`).
  std::vector<std::int64_t> requested;
};

// A nash file's content into its empty root `root`: provenance (kind "nash"), the root attributes
// (with `complete`, 1 when every requested size is there, and `sizes_requested`, "10,100,1000"),
// then the data.
void write_nash_file(const h5::Group& root, const NashTable& t, const Provenance& prov);

// Writes `t` atomically at `path` (write_nash_file).
void save_nash_file(const std::string& path, const NashTable& t, const Provenance& prov);

}  // namespace mfswarm::io
