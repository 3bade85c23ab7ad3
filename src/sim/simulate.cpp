// The Monte Carlo driver: replications in parallel over threads, each a loop of step() on its own
// SwarmState; results land at fixed (replication, time) slots, so they do not depend on which
// thread ran which replication.
#include "mfswarm/sim/simulate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "mfswarm/sim/statistics.hpp"
#include "mfswarm/sim/step.hpp"
#include "sim_internal.hpp"

namespace mfswarm {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The series of a run, in RunResult::series order.
enum SeriesId {
  kCollision,
  kInCollision,
  kMinDistance,
  kEpbMean,
  kEpbSwarm,
  kEpbMedian,
  kMeanRate,
  kMeanSpeed,
  kMeanX,
  kVarX,
  kNumSeries
};

struct SeriesInfo {
  const char* name;
  const char* units;
  const char* description;
};
constexpr SeriesInfo kSeries[kNumSeries] = {
    {"collision_fraction", "1",
     "(1/N^2) sum_i sum_{j != i} 1(|z_i - z_j| < d_s) = 2 pairs / N^2; NaN where not counted"},
    {"uavs_in_collision", "1", "fraction of UAVs with a neighbour closer than d_s"},
    {"min_distance", "m", "smallest inter-UAV centre distance"},
    {"energy_per_bit_mean", "J/bit",
     "mean over UAVs of e_i / R_i (the paper's figure; heavy-tailed under Rayleigh fading)"},
    {"energy_per_bit_swarm", "J/bit", "swarm energy per bit sum_i e_i / sum_i R_i"},
    {"energy_per_bit_median", "J/bit", "median over UAVs of e_i / R_i"},
    {"mean_rate", "bit/s", "mean drawn rate R_i over UAVs"},
    {"mean_speed", "m/s",
     "mean control speed |v_i| over UAVs (the airspeed, with a loiter's part)"},
    {"mean_x", "m", "swarm centre, x"},
    {"var_x", "m^2", "variance of x over UAVs"},
};

}  // namespace

namespace detail {
int series_count() { return kNumSeries; }
}  // namespace detail

namespace {

// The first four counters of every run; kCsUnresolved only under `cucker_smale`, kCsSubsteps only
// with its repulsion, kAccelLimited only under an acceleration limit (rotary_wing), in this order.
enum CounterId {
  kOutOfTable,
  kReflections,
  kNonfinite,
  kCompletedSteps,
  kCsUnresolved,
  kCsSubsteps,
  kAccelLimited,
  kNumCounters
};
constexpr SeriesInfo kCounters[kNumCounters] = {
    {"out_of_table", "", "UAV-steps outside the policy table's space or time range (edge-clamped)"},
    {"reflections", "", "reflections at the domain edges"},
    {"nonfinite", "", "UAV-steps with a non-finite position or rate"},
    {"completed_steps", "", "time samples computed (fewer than nt when interrupted)"},
    {"cs_unresolved", "",
     "cucker_smale: UAV-steps whose close pairs' sub-stepped flow did not meet its bound (a "
     "partner at distance 0, or a sub-step cap reached)"},
    {"cs_substeps", "",
     "cucker_smale with repulsion: sub-steps of the close pairs' flow, summed over the groups of "
     "close UAVs"},
    {"acceleration_limited", "",
     "rotary_wing: UAV-steps whose velocity change airframe.max_acceleration held back"},
};

// One replication's summaries from its rows (nt samples each).
struct RowSummary {
  double time_avg_collision = kNaN;   // mean over counted samples [-]
  double time_collision_free = kNaN;  // first counted t after which every counted c(t) = 0 [s]
  double time_avg_epb = kNaN;         // mean over samples of the swarm energy per bit [J/bit]
  double horizon_epb = kNaN;          // the horizon's energy over its bits [J/bit]
};

// epb[k] = Q_k = sum_i e_i / sum_i R_i and rate[k] = mean_i R_i at sample k, so Q_k rate[k] is
// the mean power: the horizon's ratio sum_k sum_i e_i / sum_k sum_i R_i is the rate-weighted mean
// of Q over the samples that define Q, the unweighted mean being time_avg_epb.
RowSummary summarise(const UniformAxis& time, const double* coll, const double* epb,
                     const double* rate) {
  RowSummary r;
  double sum = 0.0, sum_e = 0.0, energy = 0.0, bits = 0.0;
  int counted = 0, ne = 0;
  double free_since = kNaN;  // start of the current collision-free stretch
  for (int k = 0; k < time.size; ++k) {
    if (!std::isnan(coll[k])) {
      sum += coll[k];
      ++counted;
      if (coll[k] > 0.0) {
        free_since = kNaN;
      } else if (std::isnan(free_since)) {
        free_since = time.at(k);
      }
    }
    if (!std::isnan(epb[k])) {
      sum_e += epb[k];
      energy += epb[k] * rate[k];
      bits += rate[k];
      ++ne;
    }
  }
  if (counted > 0) r.time_avg_collision = sum / counted;
  r.time_collision_free = free_since;
  if (ne > 0) r.time_avg_epb = sum_e / ne;
  if (ne > 0) r.horizon_epb = energy / bits;
  return r;
}

}  // namespace

std::vector<double> mf_collision_prediction(const PolicyTable* t, const UniformAxis& time) {
  std::vector<double> out;
  if (!t || t->collision_fraction.empty() || t->time.size < 1) return out;
  const auto& f = t->collision_fraction;
  const int last = std::min<int>(t->time.size, static_cast<int>(f.size())) - 1;
  out.resize(static_cast<std::size_t>(time.size));
  for (int k = 0; k < time.size; ++k) {
    const double s = (time.at(k) - t->time.origin) / t->time.step;
    if (!(s > 0.0) || last == 0) {
      out[k] = f[0];
    } else if (s >= last) {
      out[k] = f[last];
    } else {
      const int j = static_cast<int>(s);
      const double w = s - j;
      out[k] = (1.0 - w) * f[j] + w * f[j + 1];
    }
  }
  return out;
}

RunResult simulate(const Scenario& s, const PolicyTable* policy, const SimOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  if (policy && s.sim.control == ControlMode::local && policy->fields != PolicyFields::all)
    throw std::invalid_argument(
        "simulate: `local` control needs the whole table (PolicyFields::all)");
  if (policy && (s.sim.control == ControlMode::table || s.sim.control == ControlMode::local)) {
    // A typed table flies only the types it was solved for (the CLI refuses it by its config).
    const int k = s.users.types == UserTypes::one ? 1 : type_partition(s).count();
    const int want = k > 1 ? k : 0;  // one type is the one-population table
    if (static_cast<int>(policy->types.size()) != want)
      throw std::invalid_argument("simulate: the table has " +
                                  std::to_string(policy->types.size()) +
                                  " user types, users.types asks for " + std::to_string(want));
  }
  const ChannelParams channel = ChannelParams::from(s);  // the scenario was validated on input
  const StepParams p = StepParams::make(s, policy, channel);
  const int reps = std::max(0, s.sim.replications);
  const int nt = p.steps + 1;
  const int n = p.n;

  RunResult res;
  res.time = UniformAxis{0.0, p.dt, nt};
  res.replications = reps;
  res.num_uavs = n;
  res.dims = p.dims;
  res.seed = s.sim.seed;
  res.floor = energy_floor(s);
  res.baseline = s.costs.w_e == 0.0;
  // `cucker_smale` reads every other UAV's position and velocity each step; the others use only
  // the table and their own state.
  res.messages_per_uav_step = s.sim.control == ControlMode::cucker_smale ? n - 1.0 : 0.0;
  res.series.resize(kNumSeries);
  for (int j = 0; j < kNumSeries; ++j) {
    Series& sr = res.series[j];
    sr.name = kSeries[j].name;
    sr.units = kSeries[j].units;
    sr.description = kSeries[j].description;
    sr.per_replication.assign(static_cast<std::size_t>(reps) * nt, kNaN);
  }
  std::vector<int> counter_ids = {kOutOfTable, kReflections, kNonfinite, kCompletedSteps};
  if (s.sim.control == ControlMode::cucker_smale) {
    counter_ids.push_back(kCsUnresolved);
    if (s.sim.cs_repulsion > 0.0) counter_ids.push_back(kCsSubsteps);
  }
  if (p.accel_budget > 0.0) counter_ids.push_back(kAccelLimited);
  int slot_of[kNumCounters];
  res.counters.resize(counter_ids.size());
  for (std::size_t j = 0; j < counter_ids.size(); ++j) {
    slot_of[counter_ids[j]] = static_cast<int>(j);
    res.counters[j].name = kCounters[counter_ids[j]].name;
    res.counters[j].description = kCounters[counter_ids[j]].description;
    res.counters[j].per_replication.assign(static_cast<std::size_t>(reps), 0);
  }
  const int every = s.sim.snapshot_every;
  const int ns = every > 0 ? p.steps / every + 1 : 0;
  for (int k = 0; k < ns; ++k) res.snapshot_times.push_back(k * every * p.dt);
  const std::size_t snap_rep = static_cast<std::size_t>(ns) * n * p.dims;  // floats per replication
  res.snapshots.assign(snap_rep * reps, 0.0f);
  const bool whole = options.replication_count < 0;
  const int first = whole ? 0 : std::clamp(options.first_replication, 0, reps);
  const int last = whole ? reps : std::clamp(first + options.replication_count, first, reps);

  int threads =
      options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::max(1, threads);
  const int workers = std::max(1, std::min(threads, last - first));
  // Threads per replication: the cores the replications leave idle, when it has several slabs
  // (or, under `cucker_smale`, several tasks of pair-sum rows).
  const bool cs = s.sim.control == ControlMode::cucker_smale;
  const bool splits = slab_count(n) > 1 || (cs && n > detail::kCuckerSmaleRows);
  const int per_rep = splits ? std::max(1, threads / workers) : 1;
  {
    const CollisionEngine e = resolve_collision_engine(s.sim.collision_engine, p.dims, n);
    res.collision_engine = collision_engine_name(e);
  }

  std::mutex mutex;  // guards the profile merge and the progress callback
  std::atomic<int> next{0};
  std::atomic<std::int64_t> steps_done{0};
  int done = 0;
  using Clock = std::chrono::steady_clock;
  Clock::time_point last_report = Clock::now();
  auto report = [&](double t, bool force) {  // called with `mutex` held
    if (!options.progress) return;
    const Clock::time_point now = Clock::now();
    if (!force && std::chrono::duration<double>(now - last_report).count() < kProgressInterval)
      return;
    last_report = now;
    SimProgress pr;
    pr.replications_done = done;
    pr.replications_total = last - first;
    pr.steps_done = steps_done.load();
    pr.steps_total = static_cast<std::int64_t>(last - first) * nt;
    pr.num_uavs = n;
    pr.time = t;
    pr.horizon = p.steps * p.dt;
    options.progress(pr);
  };
  auto worker = [&]() {
    SwarmState st;
    UserLinks users;
    Profile profile;
    std::unique_ptr<SlabPool> pool;
    if (per_rep > 1) pool = std::make_unique<SlabPool>(per_rep);
    Clock::time_point last_check = Clock::now();
    for (int r = first + next++; r < last; r = first + next++) {
      if (options.stop && options.stop->load(std::memory_order_relaxed)) break;  // none started
      const Rng rng(s.sim.seed, static_cast<std::uint32_t>(r));
      StepScratch sc;  // a fresh collision engine per replication: its tree is built on t_0
      sc.pool = pool.get();
      sc.allocate(p);
      st.resize(n, p.dims, p.consistency, p.cucker_smale, p.accel_budget > 0.0);
      init_swarm(s, rng, st);
      init_users(s, rng, st, users);
      {
        ScopedPhase ph(sc.profile, "channel");
        channel_phase(p, rng, users, st, sc.pool);
      }
      int k = 0;
      for (; k < nt; ++k) {
        if (options.stop && options.stop->load(std::memory_order_relaxed)) break;
        if (every > 0 && k % every == 0) {  // positions before the step moves them
          float* out = res.snapshots.data() + snap_rep * r +
                       static_cast<std::size_t>(k / every) * n * p.dims;
          for (int i = 0; i < n; ++i) {
            out[i * p.dims] = static_cast<float>(st.x[i]);
            if (p.dims == 2) out[i * p.dims + 1] = static_cast<float>(st.y[i]);
          }
        }
        const StepSample smp = step(p, rng, users, st, sc);
        const std::size_t at = static_cast<std::size_t>(r) * nt + k;
        auto put = [&](int id, double v) { res.series[id].per_replication[at] = v; };
        if (smp.collisions_counted) {
          put(kCollision, smp.collision_fraction);
          put(kInCollision, smp.uavs_in_collision);
          put(kMinDistance, smp.min_distance);
        }
        put(kEpbMean, smp.epb_mean);
        put(kEpbSwarm, smp.epb_swarm);
        put(kEpbMedian, smp.epb_median);
        put(kMeanRate, smp.mean_rate);
        put(kMeanSpeed, smp.mean_speed);
        put(kMeanX, smp.mean_x);
        put(kVarX, smp.var_x);
        ++steps_done;
        if (options.progress) {
          const Clock::time_point now = Clock::now();
          if (std::chrono::duration<double>(now - last_check).count() >= kProgressInterval) {
            last_check = now;
            std::lock_guard<std::mutex> lock(mutex);
            report(k * p.dt, false);
          }
        }
      }
      res.counters[kOutOfTable].per_replication[r] = st.out_of_table;
      res.counters[kReflections].per_replication[r] = st.reflections;
      res.counters[kNonfinite].per_replication[r] = st.nonfinite;
      res.counters[kCompletedSteps].per_replication[r] = k;
      if (p.cucker_smale)
        res.counters[slot_of[kCsUnresolved]].per_replication[r] = st.cs_unresolved;
      if (p.cucker_smale && p.cs_repulsion > 0.0)
        res.counters[slot_of[kCsSubsteps]].per_replication[r] = st.cs_substeps;
      if (p.accel_budget > 0.0)
        res.counters[slot_of[kAccelLimited]].per_replication[r] = st.accel_limited;
      profile.merge(sc.profile);
      std::lock_guard<std::mutex> lock(mutex);
      ++done;
      report(k == nt ? p.steps * p.dt : k * p.dt, true);
    }
    std::lock_guard<std::mutex> lock(mutex);
    res.profile.merge(profile);
  };

  if (workers == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < workers; ++t) pool.emplace_back(worker);
    for (auto& th : pool) th.join();
  }

  res.collision_fraction_mf = mf_collision_prediction(p.policy ? p.policy : policy, res.time);
  // A stopped run is incomplete and never used: no statistics of it.
  if (whole && !(options.stop && options.stop->load())) compute_statistics(res);
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

void compute_statistics(RunResult& res) {
  const int reps = res.replications;
  const int nt = res.time.size;
  // Summaries only of complete replications.
  std::vector<RowSummary> row_summary(static_cast<std::size_t>(reps));
  for (int r = 0; r < reps; ++r) {
    if (res.counters[kCompletedSteps].per_replication[r] != nt) continue;
    const std::size_t row = static_cast<std::size_t>(r) * nt;
    row_summary[r] = summarise(res.time, res.series[kCollision].per_replication.data() + row,
                               res.series[kEpbSwarm].per_replication.data() + row,
                               res.series[kMeanRate].per_replication.data() + row);
  }
  // Mean and 95% CI (Student t) over replications at every sample time.
  res.summaries.clear();
  for (Series& sr : res.series) {
    sr.mean.resize(static_cast<std::size_t>(nt));
    sr.ci95.resize(static_cast<std::size_t>(nt));
    for (int k = 0; k < nt; ++k) {
      const MeanCi m =
          reps > 0 ? mean_ci(sr.per_replication.data() + k, reps, nt) : MeanCi{kNaN, kNaN, 0};
      sr.mean[k] = m.mean;
      sr.ci95[k] = m.ci95;
    }
  }
  struct SummaryInfo {
    const char* name;
    const char* units;
    const char* description;
    double RowSummary::*field;
  };
  const SummaryInfo summaries[] = {
      {"time_avg_collision_fraction", "1", "collision fraction averaged over the counted samples",
       &RowSummary::time_avg_collision},
      {"time_collision_free", "s",
       "first counted time after which no pair collides; NaN when collisions remain at T",
       &RowSummary::time_collision_free},
      {"time_avg_energy_per_bit", "J/bit", "swarm energy per bit averaged over the samples",
       &RowSummary::time_avg_epb},
      {"horizon_energy_per_bit", "J/bit",
       "the horizon's energy over its bits, sum_t sum_i e_i / sum_t sum_i R_i over the samples",
       &RowSummary::horizon_epb},
  };
  for (const SummaryInfo& info : summaries) {
    Summary sm;
    sm.name = info.name;
    sm.units = info.units;
    sm.description = info.description;
    for (const RowSummary& rs : row_summary) sm.per_replication.push_back(rs.*info.field);
    const MeanCi m = mean_ci(sm.per_replication.data(), reps);
    sm.mean = m.mean;
    sm.ci95 = m.ci95;
    sm.defined = m.defined;
    res.summaries.push_back(std::move(sm));
  }
}

}  // namespace mfswarm
