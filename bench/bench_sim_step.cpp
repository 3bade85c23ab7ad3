// Per-phase throughput of the simulator in UAV-steps per second, on two scenes shared with the
// tests' conventions:
//   line  — the paper's density (100 UAVs per 300 m), the line's length growing with N, users
//           spread along it with sorted pairing, bandwidth per UAV fixed (per_uav, 200 kHz),
//           no mean wind (see line_scene);
//   plane — constant density (one UAV per 25 m^2, about 0.8 neighbours within d_s), control none.
// Benchmarks with /threads:2 fly two replications at once (one per core) and report the total.
// Memory per UAV (state + scratch + collision engine, including FCL's objects) is a counter.
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <cmath>

#include "mfswarm/sim/step.hpp"

namespace mfswarm {
namespace {

Scenario line_scene(int n) {
  Scenario s = paper_defaults();
  const double length = 3.0 * n;  // 100 UAVs per 300 m
  s.geometry.num_uavs = n;
  s.geometry.x_max = length;
  s.initial.mean_x = 0.5 * length;
  s.initial.std = length / 6.0;
  s.users.center_x = 0.5 * length;
  s.users.extent = length;
  s.users.pairing = Pairing::sorted;
  s.channel.bandwidth_mode = BandwidthMode::per_uav;
  s.sim.control = ControlMode::none;
  // No mean wind: benchmarks fly for thousands of steps, and a drift would pile the swarm up
  // against the reflecting edge, changing the layout being measured.
  s.wind.mean_x = 0.0;
  return s;
}

Scenario plane_scene(int n) {
  Scenario s = line_scene(n);
  const double side = 5.0 * std::sqrt(static_cast<double>(n));  // 25 m^2 per UAV
  s.geometry.dims = 2;
  s.geometry.x_max = s.geometry.y_max = side;
  s.initial.mean_x = s.initial.mean_y = 0.5 * side;
  s.initial.std = side / 6.0;
  s.users.center_x = s.users.center_y = 0.5 * side;
  s.users.extent = 0.2 * side;
  return s;
}

// One replication's flight, set up outside the timed loop.
struct Rig {
  Scenario s;
  StepParams p;
  SwarmState st;
  UserLinks users;
  StepScratch sc;
  Rng rng;
  double bytes_per_uav = 0.0;
  Rig(const Scenario& scene, CollisionEngine e, std::uint32_t rep)
      : s(scene), p(StepParams::make(s, nullptr, ChannelParams{})), rng(1, rep) {
    s.sim.collision_engine = e;
    p.scenario = &s;
    const std::size_t before = mallinfo2().uordblks + mallinfo2().hblkhd;
    st.resize(p.n, p.dims);
    init_swarm(s, rng, st);
    init_users(s, rng, st, users);
    sc.allocate(p);
    collision_phase(p, st, sc);  // FCL builds its tree on the first count
    bytes_per_uav = static_cast<double>(mallinfo2().uordblks + mallinfo2().hblkhd - before) / p.n;
    channel_phase(p, rng, users, st);
  }
};

enum Phase { kDynamics, kWind, kChannel, kCollisions, kStep };

template <Phase phase>
void run(benchmark::State& state, bool plane, CollisionEngine engine) {
  const int n = static_cast<int>(state.range(0));
  Rig rig(plane ? plane_scene(n) : line_scene(n), engine,
          static_cast<std::uint32_t>(state.thread_index()));
  rig.p.steps = 1 << 30;  // never the last step
  for (auto _ : state) {
    if constexpr (phase == kDynamics) {  // control + wind + SDE + channel
      control_phase(rig.p, rig.users, rig.st);
      wind_sde_phase(rig.p, rig.rng, rig.st);
      channel_phase(rig.p, rig.rng, rig.users, rig.st);
    } else if constexpr (phase == kWind) {
      wind_sde_phase(rig.p, rig.rng, rig.st);
    } else if constexpr (phase == kChannel) {
      channel_phase(rig.p, rig.rng, rig.users, rig.st);
    } else if constexpr (phase == kCollisions) {
      state.PauseTiming();
      wind_sde_phase(rig.p, rig.rng, rig.st);  // move, so the engine sees a new layout
      state.ResumeTiming();
      benchmark::DoNotOptimize(collision_phase(rig.p, rig.st, rig.sc));
    } else {
      benchmark::DoNotOptimize(step(rig.p, rig.rng, rig.users, rig.st, rig.sc));
    }
  }
  state.SetItemsProcessed(state.iterations() * n);
  state.counters["bytes_per_uav"] = rig.bytes_per_uav;
  state.counters["pairs"] = static_cast<double>(rig.sc.last_count.pairs);
}

// The paper's line (N = 100, the paper's defaults, FCL) under `table` and `local` control from a
// table whose v* pulls towards the line's centre, with mean-field terms for Proposition 1.
PolicyTable centre_table() {
  PolicyTable t;
  t.dims = 1;
  t.time = UniformAxis::nodes(0.0, 40.0, 801);
  t.space[0] = UniformAxis::cells(0.0, 300.0, 600);
  const std::size_t cells = 801 * 600;
  t.velocity.resize(cells);
  t.grad_psi.resize(cells);
  t.flock_q.assign(cells, 0.1);
  t.flock_s.assign(cells, 0.5);
  t.density.assign(cells, 1.0 / 300.0);
  t.value.assign(cells, 0.0);
  t.expected_rate.assign(600, 2e6);
  t.collision_fraction.assign(801, 0.0);
  for (std::size_t c = 0; c < cells; ++c) {
    const double x = t.space[0].at(static_cast<int>(c % 600));
    t.velocity[c] = 0.01 * (150.0 - x);
    t.grad_psi[c] = 0.1 - t.velocity[c] * (1e6 / 2e6 + 0.5);
  }
  return t;
}

void paper_line(benchmark::State& state, ControlMode mode) {
  static const PolicyTable table = centre_table();
  Scenario s = paper_defaults();
  s.sim.control = mode;
  s.sim.local_rate = LocalRate::instantaneous;
  const StepParams p = StepParams::make(s, &table, ChannelParams::from(s));
  SwarmState st;
  UserLinks users;
  StepScratch sc;
  const Rng rng(1, 0);
  st.resize(p.n, p.dims);
  init_swarm(s, rng, st);
  init_users(s, rng, st, users);
  sc.allocate(p);
  channel_phase(p, rng, users, st);
  for (auto _ : state) {
    if (st.step >= p.steps) {  // a new flight every 800 steps (outside the timing)
      state.PauseTiming();
      st.resize(p.n, p.dims);
      init_swarm(s, rng, st);
      sc.allocate(p);
      channel_phase(p, rng, users, st);
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(step(p, rng, users, st, sc));
  }
  state.SetItemsProcessed(state.iterations() * p.n);
  for (const PhaseTime& ph : sc.profile.phases())
    state.counters[ph.name + "_us"] = 1e6 * ph.seconds / static_cast<double>(ph.calls);
}
void BM_PaperLineTable(benchmark::State& s) { paper_line(s, ControlMode::table); }
void BM_PaperLineLocal(benchmark::State& s) { paper_line(s, ControlMode::local); }
BENCHMARK(BM_PaperLineTable)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PaperLineLocal)->Unit(benchmark::kMicrosecond);

#define MFSWARM_SIZES ->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)

void BM_LineDynamics(benchmark::State& s) { run<kDynamics>(s, false, CollisionEngine::sort); }
void BM_LineWindSde(benchmark::State& s) { run<kWind>(s, false, CollisionEngine::sort); }
void BM_LineChannel(benchmark::State& s) { run<kChannel>(s, false, CollisionEngine::sort); }
void BM_LineCollisionsFcl(benchmark::State& s) { run<kCollisions>(s, false, CollisionEngine::fcl); }
void BM_LineCollisionsSort(benchmark::State& s) {
  run<kCollisions>(s, false, CollisionEngine::sort);
}
void BM_LineCollisionsGrid(benchmark::State& s) {
  run<kCollisions>(s, false, CollisionEngine::grid);
}
void BM_LineStepFcl(benchmark::State& s) { run<kStep>(s, false, CollisionEngine::fcl); }
void BM_LineStepSort(benchmark::State& s) { run<kStep>(s, false, CollisionEngine::sort); }
void BM_LineStepGrid(benchmark::State& s) { run<kStep>(s, false, CollisionEngine::grid); }
void BM_PlaneDynamics(benchmark::State& s) { run<kDynamics>(s, true, CollisionEngine::grid); }
void BM_PlaneCollisionsFcl(benchmark::State& s) { run<kCollisions>(s, true, CollisionEngine::fcl); }
void BM_PlaneCollisionsGrid(benchmark::State& s) {
  run<kCollisions>(s, true, CollisionEngine::grid);
}
void BM_PlaneCollisionsSort(benchmark::State& s) {
  run<kCollisions>(s, true, CollisionEngine::sort);
}
void BM_PlaneStepFcl(benchmark::State& s) { run<kStep>(s, true, CollisionEngine::fcl); }
void BM_PlaneStepGrid(benchmark::State& s) { run<kStep>(s, true, CollisionEngine::grid); }

BENCHMARK(BM_LineDynamics) MFSWARM_SIZES->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_LineWindSde) MFSWARM_SIZES;
BENCHMARK(BM_LineChannel) MFSWARM_SIZES;
BENCHMARK(BM_LineCollisionsFcl) MFSWARM_SIZES;
BENCHMARK(BM_LineCollisionsSort) MFSWARM_SIZES;
BENCHMARK(BM_LineCollisionsGrid) MFSWARM_SIZES;
BENCHMARK(BM_LineStepFcl) MFSWARM_SIZES->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_LineStepSort) MFSWARM_SIZES->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_LineStepGrid) MFSWARM_SIZES->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_PlaneDynamics) MFSWARM_SIZES->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_PlaneCollisionsFcl) MFSWARM_SIZES;
BENCHMARK(BM_PlaneCollisionsGrid) MFSWARM_SIZES;
BENCHMARK(BM_PlaneCollisionsSort) MFSWARM_SIZES;
BENCHMARK(BM_PlaneStepFcl) MFSWARM_SIZES->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_PlaneStepGrid) MFSWARM_SIZES->Threads(1)->Threads(2)->UseRealTime();

}  // namespace
}  // namespace mfswarm
BENCHMARK_MAIN();
