// The floor and ceiling attributes (floor_attributes.hpp).
#include "mfswarm/io/floor_attributes.hpp"

#include <cmath>

namespace mfswarm::io {

std::vector<Attribute> energy_floor_attributes(double rate_best, double energy_floor) {
  return {{"rate_best", rate_best},
          {"rate_best_units", std::string("bit/s")},
          {"energy_floor", energy_floor},
          {"energy_floor_units", std::string("J/bit")}};
}

void write_energy_floor(const h5::Node& n, double rate_best, double energy_floor) {
  write_attributes(n, energy_floor_attributes(rate_best, energy_floor));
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
