// The ε-Nash result as its file's table (nash_table.hpp).
#include "mfswarm/study/nash_table.hpp"

#include <algorithm>
#include <cmath>

namespace mfswarm::study {

io::NashTable nash_table(const NashResult& r) {
  io::NashTable t;
  io::SizeCount reps{"replications", "replications flown", {}},
      devs{"deviators", "deviating UAVs per replication", {}};
  for (const NashSize& z : r.sizes) {
    t.sizes.push_back(z.num_uavs);
    reps.values.push_back(z.replications);
    devs.values.push_back(z.deviators);
  }
  t.counts = {reps, devs};
  struct Column {
    const char* name;
    const char* units;
    const char* description;
    double (*get)(const NashSize&);
  };
  static const Column columns[] = {
      {"share", "1", "(N - 1)/N: the weight of the others in one UAV's cost",
       [](const NashSize& z) { return z.share; }},
      {"gap_mf", "cost*s",
       "mean-field ε: J(table) - J(best response) of one UAV against the others' law",
       [](const NashSize& z) { return z.gap_mf; }},
      {"cost_table_mf", "cost*s", "mean-field J over [0, T] of one UAV flying the table",
       [](const NashSize& z) { return z.cost_table_mf; }},
      {"cost_best_mf", "cost*s", "mean-field J over [0, T] of one UAV flying its best response",
       [](const NashSize& z) { return z.cost_best_mf; }},
      {"value_best_mf", "cost*s", "the HJB's value of the best response, int m0 psi_BR(0)",
       [](const NashSize& z) { return z.value_best_mf; }},
      {"max_velocity_change", "m/s", "largest |v_BR - v_table| over the table's levels and cells",
       [](const NashSize& z) { return z.max_deviation; }},
      {"gain_mf", "cost*s",
       "mean-field prediction of gain: J(table) - J(what the deviators fly), the best response "
       "or --deviation",
       [](const NashSize& z) { return z.gain_mf; }},
      {"gain", "cost*s",
       "Monte Carlo gain J(conforming) - J(deviating) of one UAV with common random numbers: a "
       "lower bound of ε(N)",
       [](const NashSize& z) { return z.gain.mean; }},
      {"gain_ci95", "cost*s", "95% CI half-width of gain over replications",
       [](const NashSize& z) { return z.gain.ci95; }},
      {"cost_conform", "cost*s", "Monte Carlo J over [0, T] of one UAV flying the table",
       [](const NashSize& z) { return z.cost_conform.mean; }},
      {"cost_conform_ci95", "cost*s", "95% CI half-width of cost_conform",
       [](const NashSize& z) { return z.cost_conform.ci95; }},
      {"cost_deviate", "cost*s",
       "Monte Carlo J over [0, T] of one UAV flying the deviation (its best response or "
       "--deviation)",
       [](const NashSize& z) { return z.cost_deviate.mean; }},
      {"cost_deviate_ci95", "cost*s", "95% CI half-width of cost_deviate",
       [](const NashSize& z) { return z.cost_deviate.ci95; }},
  };
  for (const Column& c : columns) {
    io::CellColumn col{c.name, c.units, c.description, {}};
    for (const NashSize& z : r.sizes) col.values.push_back(c.get(z));
    t.columns.push_back(std::move(col));
  }
  t.quantities = {"cost_conform", "cost_deviate", "gain"};
  size_t most = 0;
  for (const NashSize& z : r.sizes) most = std::max(most, z.rows.size());
  t.rows.assign(r.sizes.size() * most, NAN);
  for (size_t i = 0; i < r.sizes.size(); ++i)
    std::copy(r.sizes[i].rows.begin(), r.sizes[i].rows.end(),
              t.rows.begin() + static_cast<std::ptrdiff_t>(i * most));
  t.rows_units = "cost*s";
  t.rows_description = "per replication: the mean over its deviators of each quantity";
  t.attributes = {
      {"gap_floor_mf", r.gap_floor_mf},           {"fit_mf_slope", r.fit_mf.slope},
      {"fit_mf_slope_ci95", r.fit_mf.slope_ci95}, {"fit_mf_amplitude", r.fit_mf.amplitude},
      {"fit_mf_points", r.fit_mf.points},         {"fit_mc_slope", r.fit_mc.slope},
      {"fit_mc_slope_ci95", r.fit_mc.slope_ci95}, {"fit_mc_amplitude", r.fit_mc.amplitude},
      {"fit_mc_points", r.fit_mc.points}};
  return t;
}

}  // namespace mfswarm::study
