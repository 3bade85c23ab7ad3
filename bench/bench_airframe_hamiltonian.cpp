// The Hamiltonian seam's per-cell minimisation (airframe/hamiltonian.hpp), the innermost work of
// an airframe's HJB and control solve: speed() per call for a loiter's convex curve and for the
// hovering curve (concave start), at the gradients of the paper's line (|w| ~ 0.01-1), and hold().
#include <benchmark/benchmark.h>

#include <vector>

#include "airframe_fixtures.hpp"
#include "mfswarm/airframe/hamiltonian.hpp"

namespace mfswarm {
namespace {

using test::zeng;

// Argument: the loiter radius [m] (0 hovers).
void BM_HamiltonianSpeed(benchmark::State& state) {
  const FlightModel f(zeng(static_cast<double>(state.range(0))), 1.0);
  const auto h = make_hamiltonian(f);
  std::vector<double> omega(1024);
  for (int i = 0; i < 1024; ++i) omega[i] = 0.01 + 0.001 * i;
  double sum = 0.0;
  for (auto _ : state) {
    for (double w : omega) sum += h->speed(0.3, 0.9, w).speed;
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * 1024);
}
BENCHMARK(BM_HamiltonianSpeed)->Arg(30)->Arg(0);

void BM_HamiltonianHold(benchmark::State& state) {
  const FlightModel f(zeng(static_cast<double>(state.range(0))), 1.0);
  const auto h = make_hamiltonian(f);
  double sum = 0.0;
  for (auto _ : state) {
    for (int i = 0; i < 1024; ++i) sum += h->hold(0.3, 0.9 + 1e-4 * i, 3.0).slope;
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * 1024);
}
BENCHMARK(BM_HamiltonianHold)->Arg(30)->Arg(0);

}  // namespace
}  // namespace mfswarm

BENCHMARK_MAIN();
