#pragma once
// Scenes shared by the simulator's tests: small scenarios and synthetic policy tables.
#include <cmath>
#include <cstdint>
#include <functional>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/policy/policy_table.hpp"
#include "mfswarm/sim/run_result.hpp"

namespace mfswarm::test {

// The paper's line, shortened to `horizon` seconds with `n` UAVs, no control.
inline Scenario small_line(int n, double horizon, int replications) {
  Scenario s = paper_defaults();
  s.geometry.num_uavs = n;
  s.horizon = horizon;
  s.sim.replications = replications;
  s.sim.control = ControlMode::none;
  s.output.per_replication = true;
  return s;
}

// N UAVs hovering within 1 mm of x = 150 m above users all at x = 150 m: no wind, no noise, no
// control, a_e = 0.05 W (the floor's constant power term counts too).
inline Scenario hovering(int n, double horizon, int replications) {
  Scenario s = small_line(n, horizon, replications);
  s.users.center_x = 150.0;
  s.users.extent = 0.0;
  s.initial.mean_x = 150.0;
  s.initial.std = 1e-3;
  s.wind.mean_x = 0.0;
  s.wind.eta = 0.0;
  s.costs.a_e = 0.05;
  s.sim.collision_every = 100000;  // every pair collides; counting them is not the point
  return s;
}

// A table on nodes of (t, x[, y]) whose every field is f(field, component, t, x, y); velocity
// from `vel`, the mean-field terms from `q`, `g`, `s`, `rbar` (all bilinear or constant in tests).
struct TableFields {
  std::function<double(int d, double t, double x, double y)> velocity;
  std::function<double(int d, double t, double x, double y)> grad_psi;
  std::function<double(int d, double t, double x, double y)> flock_q;
  std::function<double(double t, double x, double y)> flock_s;
  std::function<double(double x, double y)> rbar;
};

inline PolicyTable make_table(int dims, UniformAxis time, UniformAxis ax, UniformAxis ay,
                              const TableFields& f) {
  PolicyTable t;
  t.dims = dims;
  t.time = time;
  t.space = {ax, dims == 2 ? ay : UniformAxis{0.0, 1.0, 1}};
  const int ny = dims == 2 ? ay.size : 1;
  const long nc = static_cast<long>(ax.size) * ny;
  const long nt = time.size;
  t.velocity.resize(nt * nc * dims);
  t.grad_psi.resize(nt * nc * dims);
  t.flock_q.resize(nt * nc * dims);
  t.flock_s.resize(nt * nc);
  t.density.assign(nt * nc, 0.0);
  t.value.assign(nt * nc, 0.0);
  t.expected_rate.resize(nc);
  t.collision_fraction.assign(nt, 0.0);
  for (long k = 0; k < nt; ++k)
    for (int i = 0; i < ax.size; ++i)
      for (int j = 0; j < ny; ++j) {
        const long c = k * nc + static_cast<long>(i) * ny + j;
        const double tt = time.at(static_cast<int>(k)), x = ax.at(i), y = dims == 2 ? ay.at(j) : 0;
        for (int d = 0; d < dims; ++d) {
          t.velocity[c * dims + d] = f.velocity ? f.velocity(d, tt, x, y) : 0.0;
          t.grad_psi[c * dims + d] = f.grad_psi ? f.grad_psi(d, tt, x, y) : 0.0;
          t.flock_q[c * dims + d] = f.flock_q ? f.flock_q(d, tt, x, y) : 0.0;
        }
        t.flock_s[c] = f.flock_s ? f.flock_s(tt, x, y) : 0.0;
        if (k == 0) t.expected_rate[static_cast<long>(i) * ny + j] = f.rbar ? f.rbar(x, y) : 1e6;
      }
  return t;
}

// FNV-1a over the bytes of every number a run file holds.
inline std::uint64_t hash_run(const RunResult& r) {
  std::uint64_t h = 1469598103934665603ull;
  auto eat = [&](const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  auto vec = [&](const auto& v) { eat(v.data(), v.size() * sizeof(v[0])); };
  for (const Series& s : r.series) {
    vec(s.per_replication);
    vec(s.mean);
    vec(s.ci95);
  }
  for (const Summary& s : r.summaries) {
    vec(s.per_replication);
    eat(&s.mean, sizeof s.mean);
    eat(&s.ci95, sizeof s.ci95);
  }
  for (const Counter& c : r.counters) vec(c.per_replication);
  vec(r.snapshots);
  vec(r.collision_fraction_mf);
  return h;
}

}  // namespace mfswarm::test
