// The movement-aware floor of one line cell (study/move_floor.hpp): the paper's line under both
// airframes and the quick scenario's OU gust, with a 200 s horizon for the regime map's long
// cells. The budget is 2 s per line cell (issue 34).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "mfswarm/config/load.hpp"
#include "mfswarm/study/move_floor.hpp"

namespace mfswarm {
namespace {

void BM_MoveFloor(benchmark::State& state, const Scenario& s) {
  study::MoveFloor f;
  for (auto _ : state) benchmark::DoNotOptimize(f = study::move_floor(s));
  state.counters["floor_J_per_bit"] = f.energy_floor_move;
  state.counters["hjb_solves"] = f.evaluations;
  state.counters["steps"] = f.steps;
  state.counters["nodes"] = f.nodes * f.gust_nodes;
}

const bool registered = [] {
  auto cell = [](const std::vector<std::string>& sets) {
    return apply_overrides(paper_defaults(), sets);
  };
  const std::vector<std::pair<std::string, std::vector<std::string>>> cells = {
      {"paper_kinetic", {}},
      {"paper_kinetic_200s", {"time.horizon=200"}},
      {"paper_rotary", {"airframe.model=rotary_wing"}},
      {"paper_rotary_200s", {"airframe.model=rotary_wing", "time.horizon=200"}},
      {"paper_kinetic_ou", {"wind.model=ou", "wind.theta=10", "wind.sigma_u=1"}},
      {"paper_rotary_ou",
       {"airframe.model=rotary_wing", "wind.model=ou", "wind.theta=10", "wind.sigma_u=1"}},
  };
  for (const auto& [name, sets] : cells)
    benchmark::RegisterBenchmark(("BM_MoveFloor/" + name).c_str(), BM_MoveFloor, cell(sets))
        ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
}  // namespace mfswarm

BENCHMARK_MAIN();
