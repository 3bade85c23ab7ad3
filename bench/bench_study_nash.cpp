// `mfswarm nash`'s hot path: one deviator's two copies (conforming, deviating) against the N - 1
// others of the swarm per sample time (study/deviator_cost.hpp), in pair terms per second, in the
// paper's crowded initial flock N(210, 30) on the line and N((210, 150), 30 I) in the plane,
// under `gust` (the paper's kernel: a square root per pair) and `collision` (an exp more).
// Argument: N. The reference loop (one copy, one pair at a time) beside it.
#include <benchmark/benchmark.h>

#include "mfswarm/core/rng.hpp"
#include "mfswarm/study/deviator_cost.hpp"

namespace mfswarm {
namespace {

Scenario flock(int dims, Congestion c) {
  Scenario s = paper_defaults();
  s.geometry.dims = dims;
  s.costs.congestion = c;
  return s;
}

SwarmState swarm(const Scenario& s, int n) {
  SwarmState st;
  st.resize(n, s.geometry.dims);
  Scenario sn = s;
  sn.geometry.num_uavs = n;
  init_swarm(sn, Rng(1, 0), st);
  const Rng rng(1, 1);
  for (int j = 0; j < n; ++j) {
    const auto v = rng.normal2(j, 0, Purpose::test);
    st.vx[j] = 0.1 * v[0];
    st.vy[j] = s.geometry.dims == 2 ? 0.1 * v[1] : 0.0;
  }
  return st;
}

void both_copies(benchmark::State& state, int dims, Congestion c) {
  const int n = static_cast<int>(state.range(0));
  const Scenario s = flock(dims, c);
  const SwarmState sw = swarm(s, n);
  PolicyTable t;
  const study::DeviatorCost cost(s, t, n);
  const study::DeviatorPoint p[2] = {{sw.x[0], sw.y[0], 0.01, 0.0, 3e6},
                                     {sw.x[0] + 0.1, sw.y[0], 0.02, 0.0, 3e6}};
  for (auto _ : state) {
    double out[2];
    cost.both(p, sw, 0, out);
    benchmark::DoNotOptimize(out);
  }
  state.counters["pairs/s"] =
      benchmark::Counter(2.0 * (n - 1) * state.iterations(), benchmark::Counter::kIsRate);
}

void BM_NashReference(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Scenario s = flock(1, Congestion::gust);
  const SwarmState sw = swarm(s, n);
  PolicyTable t;
  const study::DeviatorCost cost(s, t, n);
  const study::DeviatorPoint p{sw.x[0], 0.0, 0.01, 0.0, 3e6};
  for (auto _ : state) benchmark::DoNotOptimize(cost.at(p, sw, 0));
  state.counters["pairs/s"] =
      benchmark::Counter(1.0 * (n - 1) * state.iterations(), benchmark::Counter::kIsRate);
}

void BM_NashLineGust(benchmark::State& s) { both_copies(s, 1, Congestion::gust); }
void BM_NashLineCollision(benchmark::State& s) { both_copies(s, 1, Congestion::collision); }
void BM_NashPlaneGust(benchmark::State& s) { both_copies(s, 2, Congestion::gust); }

BENCHMARK(BM_NashLineGust)->Arg(1000)->Arg(10000);
BENCHMARK(BM_NashLineCollision)->Arg(10000);
BENCHMARK(BM_NashPlaneGust)->Arg(10000);
BENCHMARK(BM_NashReference)->Arg(10000);

}  // namespace
}  // namespace mfswarm
BENCHMARK_MAIN();
