// The memory check of a command's work (memory_fit.hpp).
#include "mfswarm/study/memory_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>

#include "mfswarm/config/load.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/mfg/memory.hpp"
#include "mfswarm/sim/memory.hpp"
#include "mfswarm/study/tune.hpp"

namespace mfswarm::study {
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
  std::string d = g6(g.x_max - g.x_min) + " m";
  if (g.dims == 2) d += " x " + g6(g.y_max - g.y_min) + " m";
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
      instead += "mfg.dx = " + g6(*dx) + " m (now " + g6(s.mfg.dx) + " m)";
    if (const std::optional<double> h = largest_horizon(s, w, process, limit))
      instead += (instead.empty() ? "" : ", or ") + std::string("time.horizon = ") + g6(*h) +
                 " s (now " + g6(s.horizon) + " s)";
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

MemoryNeed memory_need(const Scenario& s, const Work& w, int sharers) {
  MemoryNeed n;
  n.estimate = with_process(estimate_work(s, w), w.solve ? 0.0 : w.policy_bytes);
  // Under MPI every rank on the machine holds the same work, except `solve`'s (rank 0 alone).
  n.limit = memory_limit(std::max(w.solve_threads, w.sim_threads) + 1, w.simulate ? sharers : 1);
  return n;
}

void enforce_fit(const Scenario& s, const Work& w, const MemoryNeed& need) {
  if (std::getenv("MFSWARM_SKIP_MEMORY_CHECK") == nullptr)
    require_fit(s, w, need.estimate, need.limit);
}

}  // namespace mfswarm::study
