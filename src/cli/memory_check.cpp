#include "cli/memory_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "cli/ranks.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/mfg/memory.hpp"
#include "mfswarm/sim/memory.hpp"
#include "mfswarm/study/tune.hpp"

namespace mfswarm::cli {
namespace {

// Candidates tried by a suggestion before it gives up, and of those at most this many validated.
constexpr int kMaxCandidates = 100000;
constexpr int kMaxValidations = 50;

bool fits(const Scenario& s, const Work& w, double process, const MemoryLimit& limit) {
  return estimate_work(s, w).total() + process <= limit.bytes;
}

// The first of `count` candidates (from make(i), i = 0, 1, ..) that is valid and fits; none when
// no candidate does.
template <class Make>
std::optional<Scenario> first_fit(int count, Make make, const Work& w, double process,
                                  const MemoryLimit& limit) {
  int validated = 0;
  for (int i = 0; i < std::min(count, kMaxCandidates); ++i) {
    const std::optional<Scenario> c = make(i);
    if (!c || !fits(*c, w, process, limit)) continue;
    if (validate(*c).empty()) return c;
    if (++validated >= kMaxValidations) break;
  }
  return std::nullopt;
}

// The largest time.horizon that fits: whole multiples of mfg.dt * mfg.table_every below it.
std::optional<double> largest_horizon(const Scenario& s, const Work& w, double process,
                                      const MemoryLimit& limit) {
  const double q = s.mfg.dt * std::max(1, s.mfg.table_every);
  const int top = static_cast<int>(std::floor(s.horizon / q + 1e-9));
  const std::optional<Scenario> c = first_fit(
      top - 1,
      [&](int i) -> std::optional<Scenario> {
        Scenario t = s;
        t.horizon = (top - 1 - i) * q;
        return t;
      },
      w, process, limit);
  if (!c) return std::nullopt;
  return c->horizon;
}

// The smallest mfg.dx that fits: the side in x divided into fewer whole cells.
std::optional<double> smallest_dx(const Scenario& s, const Work& w, double process,
                                  const MemoryLimit& limit) {
  const double length = s.geometry.x_max - s.geometry.x_min;
  const int cells = static_cast<int>(std::lround(length / s.mfg.dx));
  const std::optional<Scenario> c = first_fit(
      cells - 2,
      [&](int i) -> std::optional<Scenario> {
        Scenario t = s;
        t.mfg.dx = length / (cells - 1 - i);
        return t;
      },
      w, process, limit);
  if (!c) return std::nullopt;
  return c->mfg.dx;
}

std::string domain(const Scenario& s) {
  const Geometry& g = s.geometry;
  std::string d = study::g6(g.x_max - g.x_min) + " m";
  if (g.dims == 2) d += " x " + study::g6(g.y_max - g.y_min) + " m";
  return d;
}

}  // namespace

MemoryEstimate estimate_work(const Scenario& s, const Work& w) {
  const double table = w.solve ? estimate_table_bytes(s) : w.policy_bytes;
  const double kept = w.searches * estimate_table_bytes(s, true) + (w.searches > 0 ? table : 0.0);
  MemoryEstimate solve;
  if (w.solve) {
    solve = estimate_solve_memory(s, w.solve_threads);
    if (kept > 0.0) solve.add("tune", kept);
  }
  if (!w.simulate) return solve;
  MemoryEstimate run;
  run.add("table", table);
  if (kept > 0.0) run.add("tune", kept);
  for (const MemoryTerm& t : estimate_simulate_memory(s, w.sim_threads).terms)
    run.add(t.name, t.bytes);
  if (w.solve) run.add("writing", estimate_table_bytes(s, true));  // one field's copy
  return run.total() > solve.total() ? run : solve;
}

MemoryEstimate with_process(MemoryEstimate e, double counted) {
  e.add("process", std::max(0.0, process_size().resident_bytes - counted));
  return e;
}

std::string memory_line(const MemoryEstimate& e, const MemoryLimit& limit) {
  return "memory: estimated peak " + describe(e) + "; limit " + format_bytes(limit.bytes) + " (" +
         limit.source + ")";
}

void require_fit(const Scenario& s, const Work& w, const MemoryEstimate& e,
                 const MemoryLimit& limit) {
  if (e.total() <= limit.bytes) return;
  const double process = e.bytes("process");
  std::string instead;
  if (w.solve) {
    if (const std::optional<double> dx = smallest_dx(s, w, process, limit))
      instead += "mfg.dx = " + study::g6(*dx) + " m (now " + study::g6(s.mfg.dx) + " m)";
    if (const std::optional<double> h = largest_horizon(s, w, process, limit))
      instead += (instead.empty() ? "" : ", or ") + std::string("time.horizon = ") + study::g6(*h) +
                 " s (now " + study::g6(s.horizon) + " s)";
  }
  const std::string sim =
      w.simulate ? "; the run's on sim.replications, sim.snapshot_every and geometry.num_uavs" : "";
  throw InputError(
      "memory", "the estimated peak is " + describe(e) + ", more than the " +
                    format_bytes(limit.bytes) + " this process may use (" + limit.source + "); " +
                    (instead.empty() ? "no coarser mfg.dx or shorter time.horizon alone fits"
                                     : "it fits with " + instead) +
                    ", or on a smaller domain (geometry: " + domain(s) + " now)" +
                    (w.solve ? "; the table's size also depends on mfg.table_every" : "") + sim +
                    "; nothing was started");
}

void check_memory(const Scenario& s, const Work& w, bool quiet) {
  const MemoryEstimate e = with_process(estimate_work(s, w), w.solve ? 0.0 : w.policy_bytes);
  // Under MPI every rank on the machine holds the same work, except `solve`'s (rank 0 alone).
  const int sharers = w.simulate ? ranks::local_size() : 1;
  const MemoryLimit limit = memory_limit(std::max(w.solve_threads, w.sim_threads) + 1, sharers);
  if (!quiet) std::cerr << memory_line(e, limit) << '\n';
  if (std::getenv("MFSWARM_SKIP_MEMORY_CHECK") == nullptr) require_fit(s, w, e, limit);
}

SweepFit fit_sweep(const std::vector<Scenario>& scenarios, const std::vector<Work>& works,
                   int jobs) {
  SweepFit f;
  int threads = 1;
  for (const Work& w : works) threads = std::max({threads, w.solve_threads, w.sim_threads});
  f.limit = memory_limit(threads * std::max(1, jobs) + 1, ranks::local_size());
  const double process = process_size().resident_bytes;
  std::vector<double> sizes;
  for (size_t i = 0; i < scenarios.size(); ++i) {
    const MemoryEstimate e = with_process(estimate_work(scenarios[i], works[i]));
    if (e.total() <= f.limit.bytes || std::getenv("MFSWARM_SKIP_MEMORY_CHECK") != nullptr) {
      sizes.push_back(e.total() - process);
      if (e.total() > f.largest.total()) f.largest = e;
      continue;
    }
    f.skipped.push_back(static_cast<int>(i));
    try {
      require_fit(scenarios[i], works[i], e, f.limit);
    } catch (const InputError& err) {
      f.reasons.push_back(err.problems().front().message);
    }
  }
  // The largest points may run together: as many at once as the largest `jobs` of them allow.
  std::sort(sizes.rbegin(), sizes.rend());
  double sum = process;
  f.jobs = 0;
  for (int j = 0; j < std::min<int>(std::max(1, jobs), static_cast<int>(sizes.size())); ++j) {
    if (j > 0 && sum + sizes[j] > f.limit.bytes) break;
    sum += sizes[j];
    ++f.jobs;
  }
  f.jobs = std::max(1, f.jobs);
  return f;
}

}  // namespace mfswarm::cli
