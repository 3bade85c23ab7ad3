#pragma once
// The file of `mfswarm ceiling` (kind "ceiling"; layout in docs/outputs.md): one row per cell of
// a sweep under `cells/` (dimension `cell`), and the sweep's axes in `grid/` as a sweep index has
// them, its point_index pointing into `cells/cell`.
#include <string>
#include <vector>

#include "mfswarm/io/provenance.hpp"
#include "mfswarm/io/sweep_store.hpp"

namespace mfswarm::io {

// One value per cell: a coordinate (an axis' value, text and, when numeric, number) or a column.
struct CellCoordinate {
  std::string key;                  // e.g. "geometry.altitude"
  std::string units;                // "none" for names
  std::vector<std::string> values;  // per cell, as written
  std::vector<double> numbers;      // per cell, when every value is a number; else empty
};
struct CellColumn {
  std::string name, units, description;
  std::vector<double> values;  // per cell; NaN where the cell has none
};
struct CeilingTable {
  std::vector<std::string> cells;      // names, as a sweep names its points
  std::vector<std::string> variants;   // per cell
  std::vector<std::string> problems;   // per cell; empty where the cell has its values
  std::vector<std::string> overrides;  // per cell: its overrides of the base, "key=value" lines
  std::vector<CellCoordinate> coordinates;
  std::vector<CellColumn> columns;
  SweepGrid grid;  // point_index: positions in `cells`
};

// A ceiling file's content into its empty root `root`: the sweep root (write_sweep_root, kind
// "ceiling") and `num_cells`, then `cells/` and (when it has axes) `grid/`.
void write_ceiling(const h5::File& root, const SweepIdentity& id, const Provenance& prov,
                   const CeilingTable& table);

// Writes `table` atomically at `path` (write_ceiling).
void write_ceiling_file(const std::string& path, const SweepIdentity& id, const Provenance& prov,
                        const CeilingTable& table);

}  // namespace mfswarm::io
