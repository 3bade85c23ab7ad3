// The floor and ceiling attributes (floor_attributes.hpp).
#include "mfswarm/io/floor_attributes.hpp"

#include <cmath>

namespace mfswarm::io {

std::vector<Attribute> energy_floor_attributes(const EnergyFloor& f) {
  std::vector<Attribute> a;
  auto put = [&](const char* name, double v, const char* units) {
    a.push_back({name, v});
    a.push_back({std::string(name) + "_units", std::string(units)});
  };
  put("rate_best", f.rate_best, "bit/s");
  put("energy_floor", f.energy_floor, "J/bit");
  if (f.hover_floor != f.energy_floor) put("hover_floor", f.hover_floor, "J/bit");
  if (f.loiter_rate_best > 0.0) {
    put("loiter_rate_best", f.loiter_rate_best, "bit/s");
    put("loiter_floor", f.loiter_floor, "J/bit");
  }
  if (f.energy_floor_move > 0.0) put("energy_floor_move", f.energy_floor_move, "J/bit");
  return a;
}

void write_energy_floor(const h5::Node& n, const EnergyFloor& f) {
  write_attributes(n, energy_floor_attributes(f));
}

void write_saving_ceiling(const h5::Node& n, const SavingCeiling& c) {
  n.set_double("saving_ceiling", c.value);
  n.set_string("saving_ceiling_units", "1");
  n.set_double("saving_ceiling_ci95", c.ci95);
  n.set_string("saving_ceiling_ci95_units", "1");
}

SavingCeiling run_saving_ceiling(const RunResult& run) {
  const Summary* e = run.find_summary("time_avg_energy_per_bit");
  if (!run.baseline || !(run.floor.rate_best > 0.0) || e == nullptr || e->defined == 0)
    return {NAN, NAN};
  return saving_ceiling(run.floor.energy_floor, e->mean, e->ci95);
}

void write_run_floor(const h5::Node& n, const RunResult& run) {
  if (!(run.floor.rate_best > 0.0)) return;
  write_energy_floor(n, run.floor);
  const SavingCeiling c = run_saving_ceiling(run);
  if (std::isfinite(c.value)) write_saving_ceiling(n, c);
}

EnergyFloor read_energy_floor(const h5::Node& n) {
  auto get = [&](const char* name, double absent) {
    return n.has_attribute(name) ? n.get_double(name) : absent;
  };
  EnergyFloor f;
  f.rate_best = get("rate_best", 0.0);
  f.energy_floor = get("energy_floor", 0.0);
  f.hover_floor = get("hover_floor", f.energy_floor);
  f.loiter_rate_best = get("loiter_rate_best", 0.0);
  f.loiter_floor = get("loiter_floor", 0.0);
  f.energy_floor_move = get("energy_floor_move", 0.0);
  return f;
}

}  // namespace mfswarm::io
