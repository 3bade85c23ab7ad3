// Per-phase throughput of the simulator in UAV-steps per second, on four scenes:
//   Flock line  — the paper's own dense flock: the paper's 300 m line and N(210, sqrt(30)), with N
//                 raised (each UAV has ~0.15 N neighbours closer than d_s), bandwidth per UAV
//                 fixed (per_uav, 200 kHz), control none; a new flight every 800 steps;
//   Flock plane — the paper plane's initial spread N((210, 150), 30 I) (~0.05 N neighbours);
//   Sparse line — a sparse layout, not the paper's: 100 UAVs per 300 m, the line growing with N,
//                 users spread along it with sorted pairing, no mean wind (see sparse_line);
//   Sparse plane — one UAV per 25 m^2 (about 0.8 neighbours within d_s), control none.
// FlockLine*Spatial: the same under channel.consistency: spatial (the LOS state and shadowing
// evolve along each UAV's path), next to the independent draws of FlockLineChannel/StepSort.
// Benchmarks with /threads:2 fly two replications at once (one per core) and report the total;
// those with a second argument P fly one replication on P threads (slabs of UAVs, SlabPool).
// Memory per UAV (state + scratch + collision engine, including FCL's objects) is a counter.
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <cmath>
#include <ctime>
#include <memory>

#include "mfswarm/sim/step.hpp"

namespace mfswarm {
namespace {

Scenario sparse_line(int n) {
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

Scenario sparse_plane(int n) {
  Scenario s = sparse_line(n);
  const double side = 5.0 * std::sqrt(static_cast<double>(n));  // 25 m^2 per UAV
  s.geometry.dims = 2;
  s.geometry.x_max = s.geometry.y_max = side;
  s.initial.mean_x = s.initial.mean_y = 0.5 * side;
  s.initial.std = side / 6.0;
  s.users.center_x = s.users.center_y = 0.5 * side;
  s.users.extent = 0.2 * side;
  return s;
}

// The paper's dense flock with N UAVs, on the line or the paper plane.
Scenario flock(int n, bool plane,
               ChannelConsistency consistency = ChannelConsistency::independent) {
  Scenario s = paper_defaults();
  s.geometry.num_uavs = n;
  s.geometry.dims = plane ? 2 : 1;
  s.channel.bandwidth_mode = BandwidthMode::per_uav;
  s.channel.consistency = consistency;
  s.sim.control = ControlMode::none;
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
  std::unique_ptr<SlabPool> pool;
  double bytes_per_uav = 0.0;
  Rig(const Scenario& scene, CollisionEngine e, std::uint32_t rep, int threads = 1,
      const PolicyTable* table = nullptr)
      : s(scene), p(StepParams::make(s, table, ChannelParams{})), rng(1, rep) {
    s.sim.collision_engine = e;
    p.scenario = &s;
    if (threads > 1) pool = std::make_unique<SlabPool>(threads);
    sc.pool = pool.get();
    const std::size_t before = mallinfo2().uordblks + mallinfo2().hblkhd;
    resize();
    init_swarm(s, rng, st);
    init_users(s, rng, st, users);
    sc.allocate(p);
    collision_phase(p, st, sc);  // FCL builds its tree on the first count
    bytes_per_uav = static_cast<double>(mallinfo2().uordblks + mallinfo2().hblkhd - before) / p.n;
    channel_phase(p, rng, users, st, sc.pool);
  }
  // A new flight from t = 0 (the flock drifts with the wind into the edge after T).
  void restart() {
    resize();
    init_swarm(s, rng, st);
    sc.allocate(p);
    channel_phase(p, rng, users, st, sc.pool);
  }
  // The state, with the previous velocities a rotary airframe's acceleration limit needs.
  void resize() { st.resize(p.n, p.dims, p.consistency, false, p.accel_budget > 0.0); }
};

enum Phase { kDynamics, kWind, kChannel, kCollisions, kStep };
enum Scene { kSparseLine, kSparsePlane, kFlockLine, kFlockPlane, kFlockLineSpatial };

Scenario scene(Scene sc, int n) {
  switch (sc) {
    case kSparseLine:
      return sparse_line(n);
    case kSparsePlane:
      return sparse_plane(n);
    case kFlockLine:
      return flock(n, false);
    case kFlockLineSpatial:
      return flock(n, false, ChannelConsistency::spatial);
    case kFlockPlane:
      break;
  }
  return flock(n, true);
}

// range(0) = N; range(1), when given, = threads of the one replication.
template <Phase phase>
void run(benchmark::State& state, Scene where, CollisionEngine engine) {
  const int n = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const bool flock_scene =
      where == kFlockLine || where == kFlockPlane || where == kFlockLineSpatial;
  Rig rig(scene(where, n), engine, static_cast<std::uint32_t>(state.thread_index()), threads);
  if (!flock_scene) rig.p.steps = 1 << 30;  // never the last step
  // The channel alone at step 1, not 0: step 0 draws the spatial latents' stationary law.
  if (phase == kChannel) rig.st.step = 1;
  SlabPool* pool = rig.sc.pool;
  std::int64_t checks = 0;
  const std::clock_t cpu0 = std::clock();  // the process's CPU time: every thread's
  for (auto _ : state) {
    if (flock_scene && rig.st.step >= rig.p.steps) {
      state.PauseTiming();
      rig.restart();
      state.ResumeTiming();
    }
    if constexpr (phase == kDynamics) {  // control + wind + SDE + channel
      control_phase(rig.p, rig.users, rig.st, pool);
      wind_sde_phase(rig.p, rig.rng, rig.st, pool);
      channel_phase(rig.p, rig.rng, rig.users, rig.st, pool);
    } else if constexpr (phase == kWind) {
      wind_sde_phase(rig.p, rig.rng, rig.st, pool);
    } else if constexpr (phase == kChannel) {
      channel_phase(rig.p, rig.rng, rig.users, rig.st, pool);
    } else if constexpr (phase == kCollisions) {
      state.PauseTiming();
      wind_sde_phase(rig.p, rig.rng, rig.st, pool);  // move, so the engine sees a new layout
      state.ResumeTiming();
      benchmark::DoNotOptimize(collision_phase(rig.p, rig.st, rig.sc));
      checks += rig.sc.last_count.checks;
    } else {
      benchmark::DoNotOptimize(step(rig.p, rig.rng, rig.users, rig.st, rig.sc));
      checks += rig.sc.last_count.checks;
    }
  }
  state.SetItemsProcessed(state.iterations() * n);
  // CPU time of all threads per UAV-step: on a shared machine the wall time of two threads says
  // little, but this over the one-thread figure shows what the slabs cost in extra work.
  state.counters["cpu_ns_all_threads"] = 1e9 * static_cast<double>(std::clock() - cpu0) /
                                         CLOCKS_PER_SEC / static_cast<double>(state.iterations()) /
                                         n;
  state.counters["bytes_per_uav"] = rig.bytes_per_uav;
  state.counters["pairs"] = static_cast<double>(rig.sc.last_count.pairs);
  if (checks > 0)
    state.counters["pair_checks_per_s"] =
        benchmark::Counter(static_cast<double>(checks), benchmark::Counter::kIsRate);
  if constexpr (phase == kStep)
    for (const PhaseTime& ph : rig.sc.profile.phases())
      state.counters[ph.name + "_ms"] = 1e3 * ph.seconds / static_cast<double>(ph.calls);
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

// The agents' throughput under an airframe: the paper's dense flock on the line (configs/
// paper.yaml's initial density, N raised, bandwidth per UAV, sort engine), whole step on one
// thread. range(0) = N; range(1) = 0 kinetic, 1 rotary_wing with its 30 m loiter, 2 rotary_wing
// hovering; range(2) = 0 control `none`, 1 `table` (centre_table: the same velocities under
// both airframes, so the difference is the airframe's: its acceleration limit, the loiter's
// offset in the channel, the power curve in the statistics).
void BM_FlockLineAirframe(benchmark::State& state) {
  static const PolicyTable table = centre_table();
  const int n = static_cast<int>(state.range(0));
  Scenario s = flock(n, false);
  if (state.range(1) > 0) s.airframe.model = AirframeModel::rotary_wing;
  if (state.range(1) == 2) s.airframe.loiter_radius = 0.0;
  if (state.range(2) == 1) s.sim.control = ControlMode::table;
  Rig rig(s, CollisionEngine::sort, 0, 1, state.range(2) == 1 ? &table : nullptr);
  std::int64_t limited = 0;  // UAV-steps the acceleration limit held back, over the flights
  for (auto _ : state) {
    if (rig.st.step >= rig.p.steps) {
      state.PauseTiming();
      limited += rig.st.accel_limited;
      rig.restart();
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(step(rig.p, rig.rng, rig.users, rig.st, rig.sc));
  }
  state.SetItemsProcessed(state.iterations() * n);
  state.counters["accel_limited_per_step"] =
      static_cast<double>(limited + rig.st.accel_limited) / static_cast<double>(state.iterations());
  for (const PhaseTime& ph : rig.sc.profile.phases())
    state.counters[ph.name + "_ms"] = 1e3 * ph.seconds / static_cast<double>(ph.calls);
}
BENCHMARK(BM_FlockLineAirframe)
    ->ArgsProduct({{100000}, {0, 1, 2}, {0, 1}})
    ->ArgNames({"n", "airframe", "table"})
    ->Unit(benchmark::kMillisecond);

// Every benchmark has two arguments: N and the threads of its one replication.
#define MFSWARM_SIZES                                  \
  ->ArgsProduct({{1000, 10000, 100000, 1000000}, {1}}) \
      ->ArgNames({"n", "threads"})                     \
      ->Unit(benchmark::kMillisecond)
// N = 1e3 .. 1e6 on one and on two threads of one replication.
#define MFSWARM_SIZES_P                                   \
  ->ArgsProduct({{1000, 10000, 100000, 1000000}, {1, 2}}) \
      ->ArgNames({"n", "threads"})                        \
      ->Unit(benchmark::kMillisecond)                     \
      ->UseRealTime()

// The paper's dense flock, one replication on 1 or 2 threads.
void BM_FlockLineDynamics(benchmark::State& s) {
  run<kDynamics>(s, kFlockLine, CollisionEngine::sort);
}
void BM_FlockLineChannel(benchmark::State& s) {
  run<kChannel>(s, kFlockLine, CollisionEngine::sort);
}
void BM_FlockLineCollisionsSort(benchmark::State& s) {
  run<kCollisions>(s, kFlockLine, CollisionEngine::sort);
}
void BM_FlockLineCollisionsFcl(benchmark::State& s) {
  run<kCollisions>(s, kFlockLine, CollisionEngine::fcl);
}
void BM_FlockLineStepSort(benchmark::State& s) { run<kStep>(s, kFlockLine, CollisionEngine::sort); }
void BM_FlockLineChannelSpatial(benchmark::State& s) {
  run<kChannel>(s, kFlockLineSpatial, CollisionEngine::sort);
}
void BM_FlockLineStepSortSpatial(benchmark::State& s) {
  run<kStep>(s, kFlockLineSpatial, CollisionEngine::sort);
}
void BM_FlockLineStepFcl(benchmark::State& s) { run<kStep>(s, kFlockLine, CollisionEngine::fcl); }
void BM_FlockPlaneCollisionsGrid(benchmark::State& s) {
  run<kCollisions>(s, kFlockPlane, CollisionEngine::grid);
}
void BM_FlockPlaneCollisionsFcl(benchmark::State& s) {
  run<kCollisions>(s, kFlockPlane, CollisionEngine::fcl);
}
BENCHMARK(BM_FlockLineDynamics) MFSWARM_SIZES_P;
BENCHMARK(BM_FlockLineChannel) MFSWARM_SIZES_P;
BENCHMARK(BM_FlockLineCollisionsSort) MFSWARM_SIZES_P;
BENCHMARK(BM_FlockLineStepSort) MFSWARM_SIZES_P;
BENCHMARK(BM_FlockLineChannelSpatial) MFSWARM_SIZES_P;
BENCHMARK(BM_FlockLineStepSortSpatial) MFSWARM_SIZES_P;
// FCL lists every pair: ~0.075 N^2 a step; up to where it still finishes.
#define MFSWARM_SMALL \
  ->ArgsProduct({{50, 100, 200, 400, 800, 1600, 3200}, {1}})->Unit(benchmark::kMicrosecond)
BENCHMARK(BM_FlockLineCollisionsFcl) MFSWARM_SMALL;
BENCHMARK(BM_FlockLineStepFcl) MFSWARM_SMALL;
BENCHMARK(BM_FlockLineStepSort) MFSWARM_SMALL;
// The dense plane: ~0.05 N neighbours closer than d_s per UAV; the grid takes most pairs
// wholesale and checks only those near d_s, so its cost grows like N^1.5, not N^2.
BENCHMARK(BM_FlockPlaneCollisionsGrid)
    ->ArgsProduct({{1000, 3000, 10000, 30000, 100000, 300000}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_FlockPlaneCollisionsFcl)
    ->ArgsProduct({{1000, 3000, 9000}, {1}})
    ->Unit(benchmark::kMillisecond);

// Sparse layouts (not the paper's scenario): the domain grows with N.
void BM_SparseLineDynamics(benchmark::State& s) {
  run<kDynamics>(s, kSparseLine, CollisionEngine::sort);
}
void BM_SparseLineWindSde(benchmark::State& s) {
  run<kWind>(s, kSparseLine, CollisionEngine::sort);
}
void BM_SparseLineChannel(benchmark::State& s) {
  run<kChannel>(s, kSparseLine, CollisionEngine::sort);
}
void BM_SparseLineCollisionsFcl(benchmark::State& s) {
  run<kCollisions>(s, kSparseLine, CollisionEngine::fcl);
}
void BM_SparseLineCollisionsSort(benchmark::State& s) {
  run<kCollisions>(s, kSparseLine, CollisionEngine::sort);
}
void BM_SparseLineCollisionsGrid(benchmark::State& s) {
  run<kCollisions>(s, kSparseLine, CollisionEngine::grid);
}
void BM_SparseLineStepFcl(benchmark::State& s) { run<kStep>(s, kSparseLine, CollisionEngine::fcl); }
void BM_SparseLineStepSort(benchmark::State& s) {
  run<kStep>(s, kSparseLine, CollisionEngine::sort);
}
void BM_SparsePlaneDynamics(benchmark::State& s) {
  run<kDynamics>(s, kSparsePlane, CollisionEngine::grid);
}
void BM_SparsePlaneCollisionsFcl(benchmark::State& s) {
  run<kCollisions>(s, kSparsePlane, CollisionEngine::fcl);
}
void BM_SparsePlaneCollisionsGrid(benchmark::State& s) {
  run<kCollisions>(s, kSparsePlane, CollisionEngine::grid);
}
void BM_SparsePlaneStepFcl(benchmark::State& s) {
  run<kStep>(s, kSparsePlane, CollisionEngine::fcl);
}
void BM_SparsePlaneStepGrid(benchmark::State& s) {
  run<kStep>(s, kSparsePlane, CollisionEngine::grid);
}

BENCHMARK(BM_SparseLineDynamics) MFSWARM_SIZES->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_SparseLineWindSde) MFSWARM_SIZES;
BENCHMARK(BM_SparseLineChannel) MFSWARM_SIZES;
BENCHMARK(BM_SparseLineCollisionsFcl) MFSWARM_SIZES;
BENCHMARK(BM_SparseLineCollisionsSort) MFSWARM_SIZES;
BENCHMARK(BM_SparseLineCollisionsGrid) MFSWARM_SIZES;
BENCHMARK(BM_SparseLineStepFcl) MFSWARM_SIZES->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_SparseLineStepSort) MFSWARM_SIZES->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_SparsePlaneDynamics) MFSWARM_SIZES_P;
BENCHMARK(BM_SparsePlaneCollisionsFcl) MFSWARM_SIZES;
BENCHMARK(BM_SparsePlaneCollisionsGrid) MFSWARM_SIZES_P;
BENCHMARK(BM_SparsePlaneStepFcl) MFSWARM_SIZES->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_SparsePlaneStepGrid) MFSWARM_SIZES_P;

}  // namespace
}  // namespace mfswarm
BENCHMARK_MAIN();
