// Channel costs per call: the expected rate (solver), the user-averaged rate (one per MFG grid
// node), and link_budget + draw_rate (simulator, per UAV per step). Paper scenario (h = 300 m,
// 8 dB shadowing with 20 Gauss–Hermite nodes, Rayleigh, 16 user nodes). The benchmarks with an
// argument run each channel.scenario: 0 UMi-AV, 1 UMa-AV, 2 RMa-AV.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "mfswarm/channel/channel.hpp"
#include "mfswarm/channel/special.hpp"
#include "mfswarm/core/rng.hpp"

namespace mfswarm {
namespace {

// Distances swept so no call repeats the previous one's arguments [m].
double distance(std::int64_t i) { return static_cast<double>(i % 301); }

// The paper's scenario with the benchmark's channel model (argument 0) and altitude h [m].
Scenario with_model(const benchmark::State& state, double h = 300.0) {
  Scenario s = paper_defaults();
  s.channel.scenario = static_cast<ChannelScenario>(state.range(0));
  s.geometry.altitude = h;
  return s;
}

void each_model(benchmark::internal::Benchmark* b) { b->ArgName("model")->DenseRange(0, 2); }

void BM_ExpectedRate(benchmark::State& state) {
  const ChannelParams c = ChannelParams::from(with_model(state));
  std::int64_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(expected_rate(c, distance(i++)));
}
BENCHMARK(BM_ExpectedRate)->Apply(each_model);

// Both LOS states (twice the Hermite sums): at 300-600 m, P_LOS < 1 for UMi-AV at h = 100 m and
// for UMa-AV and RMa-AV at h = 30 m (P_LOS = 1 above 100 m and 40 m).
void BM_ExpectedRateTwoStates(benchmark::State& state) {
  const ChannelParams c =
      ChannelParams::from(with_model(state, state.range(0) == 0 ? 100.0 : 30.0));
  std::int64_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(expected_rate(c, 300.0 + distance(i++)));
}
BENCHMARK(BM_ExpectedRateTwoStates)->Apply(each_model);

void BM_UserAveragedRateLine(benchmark::State& state) {
  const UserAveragedRate rbar(paper_defaults());
  std::int64_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(rbar.at(distance(i++)));
}
BENCHMARK(BM_UserAveragedRateLine);

void BM_UserAveragedRatePlane(benchmark::State& state) {
  Scenario s = paper_defaults();
  s.geometry.dims = 2;
  const UserAveragedRate rbar(s);
  std::int64_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(rbar.at(distance(i++), 150.0));
}
BENCHMARK(BM_UserAveragedRatePlane);

// R-bar of a layout of K hotspots (argument), the paper's 60 m disc repeated along y = 150 m:
// one evaluation costs K times one hotspot's (the bound), plus the share-weighted sum.
void BM_UserAveragedRateHotspots(benchmark::State& state) {
  Scenario s = paper_defaults();
  s.geometry.dims = 2;
  const int k = static_cast<int>(state.range(0));
  for (int j = 0; j < k; ++j)
    s.users.hotspots.push_back(
        {40.0 + 220.0 * j / std::max(1, k - 1), 150.0, HotspotShape::uniform, 60.0, 1.0 / k});
  const UserAveragedRate rbar(s);
  std::int64_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(rbar.at(distance(i++), 140.0));
  state.counters["per_hotspot"] =
      benchmark::Counter(static_cast<double>(k), benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
}
BENCHMARK(BM_UserAveragedRateHotspots)->ArgName("hotspots")->Arg(1)->Arg(2)->Arg(4)->Arg(8);

// One simulator link per iteration: the budget at the UAV's distance, then one draw. The uniforms
// and the normal are drawn outside the timed expression's dependency only through Philox, which
// is included (it is part of the per-UAV cost of a step).
void BM_LinkBudgetDrawRate(benchmark::State& state) {
  const ChannelParams c = ChannelParams::from(with_model(state));
  const Rng rng(1, 0);
  std::uint32_t i = 0;
  for (auto _ : state) {
    const auto u = rng.uniform2(i, 0, Purpose::los);
    const auto z = rng.normal2(i, 0, Purpose::shadowing);
    const LinkBudget b = link_budget(c, distance(i));
    benchmark::DoNotOptimize(draw_rate(c, b, u[0], z[0], u[1]));
    ++i;
  }
}
BENCHMARK(BM_LinkBudgetDrawRate)->Apply(each_model);

// The same without Philox: fixed draws, distance varying.
void BM_LinkBudgetDrawRateNoRng(benchmark::State& state) {
  const ChannelParams c = ChannelParams::from(with_model(state));
  std::int64_t i = 0;
  for (auto _ : state) {
    const LinkBudget b = link_budget(c, distance(i++));
    benchmark::DoNotOptimize(draw_rate(c, b, 0.5, 0.3, 0.7));
  }
}
BENCHMARK(BM_LinkBudgetDrawRateNoRng)->Apply(each_model);

// link_budget alone, at 30 m where UMa-AV and RMa-AV evaluate their P_LOS formula.
void BM_LinkBudget(benchmark::State& state) {
  const ChannelParams c = ChannelParams::from(with_model(state, 30.0));
  std::int64_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(link_budget(c, distance(i++)));
}
BENCHMARK(BM_LinkBudget)->Apply(each_model);

// E1: our scaled implementation against libstdc++'s std::expint (unscaled), x = 1/SNR-like.
void BM_ExpintE1Scaled(benchmark::State& state) {
  double x = 1e-7;
  for (auto _ : state) {
    benchmark::DoNotOptimize(expint_e1_scaled(x));
    x = x < 100.0 ? x * 1.7 : 1e-7;
  }
}
BENCHMARK(BM_ExpintE1Scaled);

void BM_StdExpint(benchmark::State& state) {
  double x = 1e-7;
  for (auto _ : state) {
    benchmark::DoNotOptimize(std::exp(x) * -std::expint(-x));
    x = x < 100.0 ? x * 1.7 : 1e-7;
  }
}
BENCHMARK(BM_StdExpint);

}  // namespace
}  // namespace mfswarm

BENCHMARK_MAIN();
