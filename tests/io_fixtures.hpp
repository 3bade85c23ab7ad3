#pragma once
// Hand-made PolicyTable and RunResult values for the I/O tests: every field distinct and
// non-trivial, so that a swapped or dropped field fails a round trip.
#include <cmath>
#include <limits>

#include "mfswarm/policy/policy_table.hpp"
#include "mfswarm/sim/run_result.hpp"

namespace mfswarm::test {

// A table on nt x nx [x ny] with fields f_k(i) = sin(k + 0.37 i) style values.
inline PolicyTable make_policy(int dims, int nt = 5, int nx = 7, int ny = 4) {
  PolicyTable t;
  t.dims = dims;
  t.time = {0.0, 0.25, nt};
  t.space[0] = UniformAxis::cells(0.0, 300.0, nx);
  if (dims == 2) t.space[1] = UniformAxis::cells(-10.0, 30.0, ny);
  const std::size_t n = static_cast<std::size_t>(nt) * static_cast<std::size_t>(t.cells());
  auto fill = [](std::size_t size, double k) {
    std::vector<double> v(size);
    for (std::size_t i = 0; i < size; ++i) v[i] = std::sin(k + 0.37 * static_cast<double>(i)) * k;
    return v;
  };
  const std::size_t d = static_cast<std::size_t>(dims);
  t.velocity = fill(n * d, 1.0);
  t.grad_psi = fill(n * d, 2.0);
  t.flock_q = fill(n * d, 3.0);
  t.flock_s = fill(n, 4.0);
  t.density = fill(n, 5.0);
  t.value = fill(n, 6.0);
  t.expected_rate = fill(static_cast<std::size_t>(t.cells()), 7.0);
  for (double& r : t.expected_rate) r = 2e6 + 1e5 * r;
  t.collision_fraction = fill(static_cast<std::size_t>(nt), 0.1);
  t.a_m = 1.25;
  t.w_e = 0.5;
  t.rate_unit = 1e6;
  t.report.status = SolveStatus::not_converged;
  t.report.iterations = 3;
  t.report.residual_density = {0.5, 0.01, 1e-7};
  t.report.residual_velocity = {0.25, 0.02, 3e-7};
  t.report.initial_guess = "wind drift";
  t.report.profile.add("hjb", 1.5, 3);
  t.report.profile.add("fpk", 0.75, 3);
  t.report.seconds = 2.5;
  t.config_yaml = "mfg:\n  gamma: 10  # [1/m^2]\n";
  return t;
}

inline RunResult make_run(int reps = 3, int nt = 6, int num_uavs = 4, int dims = 1) {
  RunResult r;
  r.time = {0.0, 0.5, nt};
  r.replications = reps;
  r.num_uavs = num_uavs;
  r.dims = dims;
  r.seed = 4000000000u;  // above 2^31: must survive as an unsigned 32-bit seed
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 2; ++k) {
    Series s;
    s.name = k == 0 ? "collision_fraction" : "energy_per_bit";
    s.units = k == 0 ? "1" : "J/bit";
    s.description = k == 0 ? "collision fraction c(t)" : "swarm energy per bit";
    for (int i = 0; i < reps * nt; ++i) s.per_replication.push_back(0.01 * i + k);
    s.per_replication[1] = nan;  // not sampled
    for (int i = 0; i < nt; ++i) {
      s.mean.push_back(0.1 * i + k);
      s.ci95.push_back(0.001 * i);
    }
    r.series.push_back(s);
  }
  Summary m;
  m.name = "time_to_collision_free";
  m.units = "s";
  m.description = "first time with no pair closer than d_s";
  m.per_replication.assign(static_cast<std::size_t>(reps), 2.0);
  m.per_replication[0] = nan;  // never collision-free
  m.mean = 2.0;
  m.ci95 = 0.0;
  m.defined = reps - 1;
  r.summaries.push_back(m);
  Counter c;
  c.name = "clamped";
  c.description = "UAV-steps clamped at the table edge";
  for (int i = 0; i < reps; ++i) c.per_replication.push_back(std::int64_t{1} << (33 + i));
  r.counters.push_back(c);
  r.collision_fraction_mf.assign(static_cast<std::size_t>(nt), 0.25);
  r.snapshot_times = {0.0, 1.5};
  for (int i = 0; i < reps * 2 * num_uavs * dims; ++i) r.snapshots.push_back(0.5f * i);
  r.profile.add("control", 0.1, 10);
  r.profile.add("collisions", 0.2, 5);
  r.seconds = 0.75;
  return r;
}

}  // namespace mfswarm::test
