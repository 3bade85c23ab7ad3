// The floor and ceiling attributes (floor_attributes.hpp).
#include "mfswarm/io/floor_attributes.hpp"

#include <cmath>

namespace mfswarm::io {

void write_energy_floor(const h5::Node& n, double rate_best, double energy_floor) {
  n.set_double("rate_best", rate_best);
  n.set_string("rate_best_units", "bit/s");
  n.set_double("energy_floor", energy_floor);
  n.set_string("energy_floor_units", "J/bit");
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
  write_energy_floor(n, run.floor.rate_best, run.floor.energy_floor);
  const SavingCeiling c = run_saving_ceiling(run);
  if (std::isfinite(c.value)) write_saving_ceiling(n, c);
}

void read_energy_floor(const h5::Node& n, double& rate_best, double& energy_floor) {
  rate_best = n.has_attribute("rate_best") ? n.get_double("rate_best") : 0.0;
  energy_floor = n.has_attribute("energy_floor") ? n.get_double("energy_floor") : 0.0;
}

}  // namespace mfswarm::io
