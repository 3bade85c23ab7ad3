// The ceiling map's file (ceiling_file.hpp).
#include "mfswarm/io/ceiling_file.hpp"

#include <cstdint>

#include "mfswarm/io/atomic.hpp"

namespace mfswarm::io {

void write_ceiling(const h5::File& f, const SweepIdentity& id, const Provenance& prov,
                   const CeilingTable& table) {
  write_sweep_root(f, "ceiling", id, prov);
  f.set_int("num_cells", static_cast<std::int64_t>(table.cells.size()));
  const h5::Group g = f.create_group("cells");
  const std::vector<hsize_t> shape{table.cells.size()};
  const h5::Dataset cell = g.write_strings(
      "cell", table.cells, {"none", "each cell, named as a sweep names its points", 0});
  cell.make_scale("cell");
  std::vector<h5::Dataset> per_cell;
  per_cell.push_back(g.write_strings("variant", table.variants, {"none", "the cell's variant", 0}));
  per_cell.push_back(g.write_strings(
      "problem", table.problems,
      {"none",
       "why the cell has no ceiling (outside its channel model, or its drift density "
       "leaves the domain); empty where it has one",
       0}));
  per_cell.push_back(g.write_strings(
      "overrides", table.overrides,
      {"none", "the cell's overrides of the base config, one key=value per line (as --set)", 0}));
  for (const CellCoordinate& c : table.coordinates)
    per_cell.push_back(c.numbers.size() == table.cells.size() && !c.numbers.empty()
                           ? g.write(c.key, shape, c.numbers, {c.units, "the cell's " + c.key, 0})
                           : g.write_strings(c.key, c.values, {"none", "the cell's " + c.key, 0}));
  for (const CellColumn& c : table.columns)
    per_cell.push_back(g.write(c.name, shape, c.values, {c.units, c.description, 0}));
  for (const h5::Dataset& d : per_cell) d.attach_scale(cell, 0);
  if (!table.grid.axes.empty()) write_sweep_grid(f, table.grid);
}

void write_ceiling_file(const std::string& path, const SweepIdentity& id, const Provenance& prov,
                        const CeilingTable& table) {
  write_file_atomically(path, [&](h5::File& f) { write_ceiling(f, id, prov, table); });
}

}  // namespace mfswarm::io
