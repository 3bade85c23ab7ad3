// The ceiling map as its file's table (ceiling_table.hpp).
#include "mfswarm/study/ceiling_table.hpp"

#include <algorithm>
#include <cmath>

#include "mfswarm/core/error.hpp"
#include "mfswarm/study/sweep_grid.hpp"
#include "mfswarm/study/value_list.hpp"

namespace mfswarm::study {

io::CeilingTable ceiling_table(const SweepSpec& spec, const std::vector<CeilingCell>& cells) {
  io::CeilingTable t;
  std::vector<SweepPoint> points;
  for (const CeilingCell& c : cells) points.push_back(c.point);
  t.grid = sweep_grid(spec, points);
  for (const std::string& key : spec.keys()) {
    io::CellCoordinate c;
    c.key = key;
    for (const CeilingCell& cell : cells)
      for (const auto& [k, v] : cell.point.coordinates)
        if (k == key) c.values.push_back(v);
    c.units = "none";
    for (const io::SweepGridAxis& a : t.grid.axes)
      if (a.key == key) c.units = a.units;
    try {
      for (const std::string& v : c.values) c.numbers.push_back(parse_number(key, v));
    } catch (const InputError&) {
      c.numbers.clear();
    }
    if (c.values.size() == cells.size()) t.coordinates.push_back(std::move(c));
  }
  struct Column {
    const char* name;
    const char* units;
    const char* description;
    double (*get)(const CeilingCell&);
  };
  static const Column columns[] = {
      {"rate_best", "bit/s", "R_best: the best expected rate of a UAV's own link",
       [](const CeilingCell& c) { return c.ceiling.floor.rate_best; }},
      {"energy_floor", "J/bit",
       "E_floor = (P_u + a_e) / R_best: no policy's energy per bit is lower",
       [](const CeilingCell& c) { return c.ceiling.floor.energy_floor; }},
      {"rate_start", "bit/s", "user-averaged expected rate over the initial density",
       [](const CeilingCell& c) { return c.ceiling.rate_start; }},
      {"rate_drift", "bit/s",
       "the drift baseline's user-averaged expected rate, averaged over the samples",
       [](const CeilingCell& c) { return c.ceiling.rate_drift; }},
      {"energy_drift", "J/bit",
       "the drift baseline's mean-field energy per bit (w_e = 0, no control), averaged over the "
       "samples",
       [](const CeilingCell& c) { return c.ceiling.energy_drift; }},
      {"saving_ceiling", "1",
       "1 - E_floor / E_drift: no policy saves more against the drift baseline",
       [](const CeilingCell& c) { return c.ceiling.saving_ceiling; }},
      {"mass_outside", "1", "the drift density's largest share outside the domain over the horizon",
       [](const CeilingCell& c) { return c.ceiling.mass_outside; }},
  };
  for (const Column& col : columns) {
    io::CellColumn c{col.name, col.units, col.description, {}};
    for (const CeilingCell& cell : cells)
      c.values.push_back(cell.problem.empty() ? col.get(cell) : NAN);
    t.columns.push_back(std::move(c));
  }
  // The movement-aware columns, only when some cell has them (a plane map's file is as before).
  static const Column moves[] = {
      {"energy_drift_horizon", "J/bit",
       "the drift baseline's whole-horizon energy per bit, its total energy over its total bits",
       [](const CeilingCell& c) { return c.ceiling.energy_drift_horizon; }},
      {"energy_floor_move", "J/bit",
       "E_move: no policy's whole-horizon energy per bit is lower when each UAV pays for its "
       "moves (Dinkelbach over one UAV's offset HJB)",
       [](const CeilingCell& c) { return c.move.energy_floor_move; }},
      {"move_ceiling", "1",
       "1 - E_move / energy_drift_horizon: the movement-aware ceiling on any saving against the "
       "drift baseline",
       [](const CeilingCell& c) { return c.move_ceiling; }},
  };
  if (std::any_of(cells.begin(), cells.end(), [](const CeilingCell& c) { return c.has_move(); }))
    for (const Column& col : moves) {
      io::CellColumn c{col.name, col.units, col.description, {}};
      for (const CeilingCell& cell : cells)
        c.values.push_back(cell.has_move() ? col.get(cell) : NAN);
      t.columns.push_back(std::move(c));
    }
  for (const CeilingCell& cell : cells) {
    t.cells.push_back(cell.point.name);
    t.variants.push_back(cell.point.variant);
    t.problems.push_back(cell.problem);
    std::string lines;
    for (const std::string& o : cell.point.overrides) lines += o + "\n";
    t.overrides.push_back(lines);
  }
  return t;
}

}  // namespace mfswarm::study
