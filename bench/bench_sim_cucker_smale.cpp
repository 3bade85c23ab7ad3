// The `cucker_smale` velocity step (exact O(N^2) pair sums) in pair interactions per second, in the
// paper plane's initial flock N((210, 150), 30 I) with the paper's kernel (gamma = 10, beta = 1/2:
// a square root per pair) and with beta = 0.3, theta = 2 (SLEEF's exp and log per pair), repulsion
// on; and the default classic flock (the paper's kernel, no repulsion). Arguments: N, and the
// threads of the replication's SlabPool. Beside them the mesh at N = 10^4 and 10^5.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "mfswarm/sim/step.hpp"

namespace mfswarm {
namespace {

// mesh: the paper's line flock N(210, 30) with sim.cs_method: mesh, the paper's kernel, no
// repulsion; the others the plane's flock with exact sums.
enum class CsVariant { paper, general, classic, mesh };

Scenario cs_flock(int n, CsVariant v) {
  Scenario s = paper_defaults();
  s.geometry.num_uavs = n;
  s.sim.control = ControlMode::cucker_smale;
  if (v == CsVariant::mesh) {
    s.sim.cs_method = CsMethod::mesh;
    return s;
  }
  s.geometry.dims = 2;
  s.sim.cs_repulsion = v == CsVariant::classic ? 0.0 : 0.01;
  if (v == CsVariant::general) {
    s.mfg.beta = 0.3;
    s.sim.cs_repulsion_exponent = 2.0;
  }
  return s;
}

// One velocity step; counted in pair interactions per second for the exact sums, in UAV-steps
// per second for the mesh.
void cs_step(benchmark::State& state, CsVariant v) {
  const int n = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const Scenario s = cs_flock(n, v);
  const StepParams p = StepParams::make(s, nullptr, ChannelParams{});
  SwarmState st;
  st.resize(n, s.geometry.dims, ChannelConsistency::independent, true);
  init_swarm(s, Rng(1, 0), st);
  st.step = 1;  // step 0 keeps the drawn velocities
  UserLinks users;
  std::unique_ptr<SlabPool> pool;
  if (threads > 1) pool = std::make_unique<SlabPool>(threads);
  // Every iteration flies the same step from the drawn state (the kick would otherwise pile up on
  // positions that never move): the velocities are put back, O(N) against the step's O(N^2).
  const std::vector<double> vx0 = st.vx, vy0 = st.vy;
  for (auto _ : state) {
    std::copy(vx0.begin(), vx0.end(), st.vx.begin());
    std::copy(vy0.begin(), vy0.end(), st.vy.begin());
    control_phase(p, users, st, pool.get());
    benchmark::DoNotOptimize(st.vx.data());
  }
  const double per_step = v == CsVariant::mesh ? n : static_cast<double>(n) * n;
  state.counters[v == CsVariant::mesh ? "UAV-steps/s" : "pairs/s"] = benchmark::Counter(
      per_step * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_CuckerSmaleStep(benchmark::State& s) { cs_step(s, CsVariant::paper); }
void BM_CuckerSmaleStepGeneral(benchmark::State& s) { cs_step(s, CsVariant::general); }
void BM_CuckerSmaleStepClassic(benchmark::State& s) { cs_step(s, CsVariant::classic); }
void BM_CuckerSmaleMesh(benchmark::State& s) { cs_step(s, CsVariant::mesh); }

BENCHMARK(BM_CuckerSmaleStep)->Args({100, 1})->Args({2000, 1})->Args({2000, 2})->UseRealTime();
BENCHMARK(BM_CuckerSmaleStepGeneral)->Args({100, 1})->Args({2000, 1})->UseRealTime();
BENCHMARK(BM_CuckerSmaleStepClassic)->Args({100, 1})->Args({2000, 1})->UseRealTime();
BENCHMARK(BM_CuckerSmaleMesh)
    ->Args({10000, 1})
    ->Args({100000, 1})
    ->Args({100000, 2})
    ->UseRealTime();

}  // namespace
}  // namespace mfswarm
BENCHMARK_MAIN();
