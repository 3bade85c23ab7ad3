// The drift baseline's ceiling of one cell (study/drift_ceiling.hpp) in the regime map's slowest
// layouts: the paper's line, its `wide` and `two_hotspots` layouts at 12 m under RMa-AV (the
// panels of a wide layout at low altitude are the costly part), and a plane cell. The budget is
// 1 s per cell (docs/regimes.md).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "mfswarm/config/load.hpp"
#include "mfswarm/study/drift_ceiling.hpp"

namespace mfswarm {
namespace {

void BM_DriftCeiling(benchmark::State& state, const Scenario& s) {
  for (auto _ : state) benchmark::DoNotOptimize(study::drift_ceiling(s).saving_ceiling);
  state.counters["ceiling_percent"] = 100.0 * study::drift_ceiling(s).saving_ceiling;
}

Scenario cell(const std::vector<std::string>& more) {
  std::vector<std::string> sets = {"channel.bandwidth_mode=per_uav", "channel.shadowing=3gpp"};
  sets.insert(sets.end(), more.begin(), more.end());
  return apply_overrides(paper_defaults(), sets);
}

const bool registered = [] {
  const std::vector<std::string> low = {"channel.scenario=rma_av", "geometry.altitude=12",
                                        "channel.bandwidth_per_uav_hz=2e7"};
  auto with = [&](std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  benchmark::RegisterBenchmark("BM_DriftCeiling/paper_disc", BM_DriftCeiling, cell({}))
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_DriftCeiling/rma_12m_wide", BM_DriftCeiling,
                               cell(with(low, {"users.extent=300"})))
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(
      "BM_DriftCeiling/rma_12m_two_hotspots", BM_DriftCeiling,
      cell(with(low, {"users.hotspots=[{center_x: 75, extent: 30, share: 0.5}, "
                      "{center_x: 225, extent: 30, share: 0.5}]"})))
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_DriftCeiling/plane_paper", BM_DriftCeiling,
                               cell({"geometry.dims=2", "mfg.dx=2"}))
      ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
}  // namespace mfswarm

BENCHMARK_MAIN();
