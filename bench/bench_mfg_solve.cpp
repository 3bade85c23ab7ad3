// The paper's case (1-D, gamma = 10) solved to a residual of 1e-6 on one core: the issue's
// targets are <= 0.5 s at dx = 0.5 m, dt = 0.05 s, T = 40 s; <= 2 s at dx = 0.25 m; <= 5 s with
// the gust coupling. Counters: fixed-point iterations, seconds per iteration and per phase.
// Run with --benchmark_repetitions=3 for a median.
#include <benchmark/benchmark.h>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/mfg/solve.hpp"

namespace mfswarm {
namespace {

void run(benchmark::State& state, const Scenario& s) {
  PolicyTable t;
  for (auto _ : state) {
    t = solve_mfg(s);
    benchmark::DoNotOptimize(t.velocity.data());
  }
  const SolveReport& r = t.report;
  state.counters["iterations"] = r.iterations;
  state.counters["converged"] = r.status == SolveStatus::converged ? 1 : 0;
  state.counters["s_per_iteration"] = r.seconds / (r.iterations + 1);  // + the final pass
  state.counters["nx"] = t.space[0].size;
  state.counters["nt"] = t.time.size;
  for (const char* phase : {"hjb", "fpk", "control", "convolution", "rate"})
    state.counters[std::string("s_") + phase] = r.profile.seconds(phase);
}

// Arguments: dx in mm, dt in ms.
void BM_PaperCase(benchmark::State& state) {
  Scenario s = paper_defaults();
  s.mfg.dx = state.range(0) * 1e-3;
  s.mfg.dt = state.range(1) * 1e-3;
  run(state, s);
}
BENCHMARK(BM_PaperCase)
    ->Args({500, 50})
    ->Args({250, 50})
    ->Args({1000, 50})
    ->Args({500, 100})
    ->Args({500, 25})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// Argument: initial Anderson mixing in percent (the default 10; 100 takes full steps and halves
// them only when the residual grows).
void BM_PaperCaseMixing(benchmark::State& state) {
  Scenario s = paper_defaults();
  s.mfg.anderson_mixing = state.range(0) * 1e-2;
  run(state, s);
}
BENCHMARK(BM_PaperCaseMixing)->Arg(100)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Gust(benchmark::State& state) {
  Scenario s = paper_defaults();
  s.costs.congestion = Congestion::gust;
  s.mfg.anderson_mixing = state.range(0) * 1e-2;
  run(state, s);
}
BENCHMARK(BM_Gust)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Collision(benchmark::State& state) {
  Scenario s = paper_defaults();
  s.costs.congestion = Congestion::collision;
  s.mfg.anderson_mixing = state.range(0) * 1e-2;
  run(state, s);
}
BENCHMARK(BM_Collision)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond)->Iterations(1);

// The paper's case under an airframe. Argument: 0 kinetic (the paper's), 1 rotary_wing with its
// default 30 m loiter, 2 rotary_wing hovering (the relaxed control).
void BM_PaperAirframe(benchmark::State& state) {
  Scenario s = paper_defaults();
  if (state.range(0) > 0) s.airframe.model = AirframeModel::rotary_wing;
  if (state.range(0) == 2) s.airframe.loiter_radius = 0.0;
  run(state, s);
}
BENCHMARK(BM_PaperAirframe)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace mfswarm

BENCHMARK_MAIN();
