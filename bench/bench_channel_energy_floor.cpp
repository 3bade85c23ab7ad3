// The energy-per-bit floor of every shipped scenario (configs/*.yaml; a sweep file's base
// scenario): the scan of E[R] over d2D and its golden-section refinement. The budget is 1 s per
// scenario (docs/model.md section 13).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "mfswarm/channel/energy_floor.hpp"
#include "mfswarm/config/load.hpp"

namespace mfswarm {
namespace {

// The scenario of a config file; a `sweep:` block (the last top-level key) is cut off.
Scenario shipped(const std::string& path) {
  std::string text = read_config_text(path);
  const std::size_t at = text.find("\nsweep:");
  if (at != std::string::npos) text.resize(at + 1);
  return load_scenario_string(text, path);
}

void BM_EnergyFloor(benchmark::State& state, const Scenario& s) {
  for (auto _ : state) benchmark::DoNotOptimize(energy_floor(s).energy_floor);
  const EnergyFloor f = energy_floor(s);
  state.counters["rate_best_bit_per_s"] = f.rate_best;
  state.counters["floor_nJ_per_bit"] = 1e9 * f.energy_floor;
}

const bool registered = [] {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(MFSWARM_SOURCE_DIR "/configs"))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  for (const std::string& f : files)
    benchmark::RegisterBenchmark(
        ("BM_EnergyFloor/" + std::filesystem::path(f).stem().string()).c_str(), BM_EnergyFloor,
        shipped(f))
        ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
}  // namespace mfswarm

BENCHMARK_MAIN();
