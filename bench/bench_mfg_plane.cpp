// The paper plane (configs/paper_plane.yaml: 300 m square, users on a 60 m disc, wind (-3, 0))
// solved to 1e-6 with dt = 0.05 s, T = 40 s on both cores. The targets: <= 30 s at
// dx = 2 m and <= 120 s at dx = 1 m; `gust` at dx = 1 m <= 5 min. Counters: iterations, seconds
// per iteration and per phase, cells, and the time per level and iteration (how it grows with the
// number of cells). Arguments: dx in mm, horizon in s, threads, coupling (0 none, 1 gust,
// 2 collision). Run with --benchmark_filter and --benchmark_repetitions=3 for a median.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/mfg/collision.hpp"
#include "mfswarm/mfg/convolution.hpp"
#include "mfswarm/mfg/solve.hpp"
#include "mfswarm/mfg/transport.hpp"
#include "mfswarm/mfg/workers.hpp"

namespace mfswarm {
namespace {

Scenario paper_plane() {
  Scenario s = paper_defaults();
  s.geometry.dims = 2;
  return s;
}

// airframe: 0 kinetic (the paper's), 1 rotary_wing with its 30 m loiter
// (configs/plane_rotary.yaml), 2 rotary_wing hovering (the relaxed control).
void plane_solve(benchmark::State& state, int stride, int airframe = 0) {
  Scenario s = paper_plane();
  if (airframe > 0) s.airframe.model = AirframeModel::rotary_wing;
  if (airframe == 2) s.airframe.loiter_radius = 0.0;
  s.mfg.dx = state.range(0) * 1e-3;
  s.horizon = static_cast<double>(state.range(1));
  s.costs.congestion = static_cast<Congestion>(state.range(3));
  if (s.costs.congestion == Congestion::gust) {  // configs/paper_plane_gust.yaml
    s.wind.model = WindModel::ou;
    s.wind.theta = 10.0;
    s.wind.sigma_u = 1.0;
    s.mfg.anderson_mixing = 0.5;
    s.mfg.plain_mixing = 0.7;
    s.mfg.coarse_grids = 1;
  }
  // The table at every 4th level above 40 000 cells (dx < 1.5 m): 4 GB otherwise.
  const double cells = (300.0 / s.mfg.dx) * (300.0 / s.mfg.dx);
  s.mfg.table_every = cells > 40000 ? 4 : 1;
  SolveOptions o;
  o.threads = static_cast<int>(state.range(2));
  o.anderson_stride = stride;
  PolicyTable t;
  for (auto _ : state) {
    t = solve_mfg(s, o);
    benchmark::DoNotOptimize(t.velocity.data());
  }
  const SolveReport& r = t.report;
  const double levels = t.time.size * s.mfg.table_every - (s.mfg.table_every - 1);
  state.counters["iterations"] = r.iterations;
  state.counters["converged"] = r.status == SolveStatus::converged ? 1 : 0;
  state.counters["cells"] = t.cells();
  // Per iteration of this grid: the rate and the coarse grids' solves (gust) are not in it.
  const double own = r.seconds - r.profile.seconds("rate") - r.profile.seconds("coarse grids");
  state.counters["s_per_iteration"] = own / (r.iterations + 1);
  state.counters["us_per_level_iteration"] = 1e6 * own / ((r.iterations + 1) * levels);
  state.counters["s_coarse_grids"] = r.profile.seconds("coarse grids");
  for (const char* phase :
       {"hjb", "fpk", "control", "convolution", "rate", "mixing", "table", "setup"})
    state.counters[std::string("s_") + phase] = r.profile.seconds(phase);
  state.counters["cf_T"] = t.collision_fraction.back();
  // Time averages (trapezoid over the table's levels) of the MF collision fraction and of the MF
  // energy per bit, int m (a_m |v|^2 / 2 + P_u + a_e) / int m Rbar [J/bit].
  const int n = t.cells(), nt = t.time.size;
  const double power = 0.19952623149688797 + s.costs.a_e;  // 23 dBm [W]
  double cf = 0.0, epb = 0.0;
  for (int k = 0; k < nt; ++k) {
    double e = 0.0, r = 0.0;
    for (int i = 0; i < n; ++i) {
      const size_t c = static_cast<size_t>(k) * n + i;
      const double vx = t.velocity[2 * c], vy = t.velocity[2 * c + 1];
      e += t.density[c] * (0.5 * s.costs.a_m * (vx * vx + vy * vy) + power);
      r += t.density[c] * t.expected_rate[i];
    }
    const double w = (k == 0 || k == nt - 1) ? 0.5 : 1.0;
    cf += w * t.collision_fraction[k];
    epb += w * e / r;
  }
  state.counters["cf_avg"] = cf / (nt - 1);
  if (airframe == 0) state.counters["epb_avg"] = epb / (nt - 1);  // the kinetic energy above
}
void BM_PaperPlane(benchmark::State& state) { plane_solve(state, 0); }

// The same with Anderson's coarse levels every k-th level (fifth argument; the default is 8 at
// 2 m and 30 at 1 m): how the iterations of `gust` depend on the stride, at the cost of 2 m.
void BM_PaperPlaneStride(benchmark::State& state) {
  plane_solve(state, static_cast<int>(state.range(4)));
}
BENCHMARK(BM_PaperPlaneStride)
    ->Args({2000, 40, 2, 1, 8})
    ->Args({2000, 40, 2, 1, 15})
    ->Args({2000, 40, 2, 1, 30})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// Short horizons for the growth with cells; the cases at T = 40 s; dx = 0.5 m at T = 40 s
// needs about 12 GB (v alone is 4.6 GB), more than this shared machine can spare.
BENCHMARK(BM_PaperPlane)
    ->Args({5000, 5, 2, 0})
    ->Args({3000, 5, 2, 0})
    ->Args({2000, 5, 2, 0})
    ->Args({1000, 5, 2, 0})
    ->Args({2000, 5, 1, 0})
    ->Args({2000, 40, 2, 0})
    ->Args({1000, 40, 2, 0})
    ->Args({1000, 40, 2, 1})
    ->Args({2000, 10, 2, 0})  // the resolution study at T = 10 s, down to dx = 0.5 m
    ->Args({1000, 10, 2, 0})
    ->Args({500, 10, 2, 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// The paper plane under an airframe, both threads, no coarse grid: the target is a
// rotary_wing solve within 1.5x of the kinetic one at dx = 1 m. Arguments: plane_solve's four
// (dx in mm, horizon in s, threads, coupling) and the airframe (0 kinetic, 1 rotary_wing, 2 its
// hovering).
void BM_PlaneAirframe(benchmark::State& state) {
  plane_solve(state, 0, static_cast<int>(state.range(4)));
}
BENCHMARK(BM_PlaneAirframe)
    ->Args({2000, 40, 2, 0, 0})
    ->Args({2000, 40, 2, 0, 1})
    ->Args({1000, 40, 2, 0, 0})
    ->Args({1000, 40, 2, 0, 1})
    ->Args({4000, 40, 2, 0, 0})
    ->Args({4000, 40, 2, 0, 1})
    ->Args({4000, 40, 2, 0, 2})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// One time level of each transport equation on the paper plane's initial Gaussian (std sqrt(30) m
// at (210, 150), zero below 1e-30 of its peak) with the wind's drift, WENO5, dt = 0.05 s: the
// per-level cost of the phases and how it grows with the number of cells. Arguments: dx in mm,
// threads.
struct PlaneLevel {
  int nx, ny;
  double dx;
  std::vector<double> m, b, c, M, G;
  explicit PlaneLevel(double h) : nx(static_cast<int>(std::lround(300.0 / h))), ny(nx), dx(h) {
    const size_t n = static_cast<size_t>(nx) * ny;
    m.resize(n);
    b.assign(2 * n, 0.0);
    c.assign(n, 1.0);
    M.assign(n, 1.0);
    G.assign(2 * n, 0.0);
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) {
        const double x = (i + 0.5) * dx - 210.0, y = (j + 0.5) * dx - 150.0;
        const size_t k = static_cast<size_t>(i) * ny + j;
        m[k] = std::exp(-(x * x + y * y) / 60.0) / (60.0 * M_PI);
        b[k] = -3.0 - 0.01 * x;
        b[n + k] = -0.01 * y;
        c[k] = 1.0 + 1e-4 * (x * x + y * y);
      }
    // The FPK's tail cut, as every solved level has it: m = 0 beyond about 64 m of the centre.
    const double cut = 1e-30 * *std::max_element(m.begin(), m.end());
    for (double& v : m) v = v < cut ? 0.0 : v;
  }
};

void BM_FpkLevel(benchmark::State& state) {
  PlaneLevel p(state.range(0) * 1e-3);
  Workers w(static_cast<int>(state.range(1)));
  FpkStepper f(FpkScheme::weno5, p.nx, p.ny, p.dx, p.dx, 0.0);
  f.set_workers(&w);
  std::vector<double> m = p.m;
  for (auto _ : state) {
    m = p.m;
    f.step(m.data(), p.b.data(), p.b.data(), 0.05);
    benchmark::DoNotOptimize(m.data());
  }
  state.counters["cells"] = static_cast<double>(p.m.size());
}
BENCHMARK(BM_FpkLevel)->ArgsProduct({{2000, 1000}, {1, 2}})->Unit(benchmark::kMicrosecond);

void BM_ConvolutionLevel(benchmark::State& state) {
  // One forward transform and one kernel product back, the unit of the nonlocal terms.
  PlaneLevel p(state.range(0) * 1e-3);
  FftConvolution conv(p.nx, p.ny);
  const int k = conv.add_kernel(interaction_weights(p.nx, p.ny, p.dx, p.dx, 10.0, 0.5));
  std::vector<double> out(p.m.size());
  for (auto _ : state) {
    conv.apply(k, p.m.data(), out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["cells"] = static_cast<double>(p.m.size());
}
BENCHMARK(BM_ConvolutionLevel)->Arg(2000)->Arg(1000)->Unit(benchmark::kMicrosecond);

void BM_HjbLevel(benchmark::State& state) {
  PlaneLevel p(state.range(0) * 1e-3);
  Workers w(static_cast<int>(state.range(1)));
  HjbStepper h(FpkScheme::weno5, p.nx, p.ny, p.dx, p.dx, 0.0, -3.0, 0.0);
  h.set_workers(&w);
  const HamiltonianLevel lev{p.c.data(), p.M.data(), p.G.data()};
  std::vector<double> psi(p.m.size(), 0.0), grad(2 * p.m.size());
  for (auto _ : state) {
    h.step(psi.data(), lev, lev, 0.05, grad.data());
    benchmark::DoNotOptimize(psi.data());
  }
  state.counters["cells"] = static_cast<double>(p.m.size());
}
BENCHMARK(BM_HjbLevel)->ArgsProduct({{2000, 1000}, {1, 2}})->Unit(benchmark::kMicrosecond);

void BM_CollisionFractionLevel(benchmark::State& state) {
  // The MF collision fraction of one table level (serial): 0, the piecewise-constant density's
  // tent weights as before the functional was sharpened; 1, collision_fraction (the sharpened
  // cubic weights, their computation included).
  PlaneLevel p(state.range(0) * 1e-3);
  const double ds = 2.5;
  const PlanePairWeights tent = collision_pair_weights(p.dx, p.dx, ds, PairSpline::tent);
  double c = 0.0;
  for (auto _ : state) {
    c = state.range(1) == 0 ? pair_sum(p.m.data(), p.nx, p.ny, tent)
                            : collision_fraction(p.m.data(), p.nx, p.ny, p.dx, p.dx, ds);
    benchmark::DoNotOptimize(c);
  }
  state.counters["cells"] = static_cast<double>(p.m.size());
  state.counters["c"] = c;
}
BENCHMARK(BM_CollisionFractionLevel)
    ->ArgsProduct({{2000, 1000}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mfswarm

BENCHMARK_MAIN();
