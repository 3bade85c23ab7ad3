#include "mfswarm/study/tune.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "mfswarm/config/load.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/io/floor_attributes.hpp"
#include "mfswarm/io/layout.hpp"
#include "mfswarm/io/policy_file.hpp"
#include "mfswarm/io/provenance.hpp"
#include "mfswarm/io/run_file.hpp"
#include "mfswarm/study/pipeline.hpp"

namespace mfswarm::study {

std::string g6(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string tune_override(const std::string& key, double value) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);  // shortest text that reads back
  return key + "=" + std::string(buf, r.ptr);
}

void check_tune_request(const Scenario& base, const TuneRequest& r) {
  if (!(r.lo > 0.0) || !(r.lo < r.hi) || !std::isfinite(r.hi))
    throw InputError("--range", "'" + g6(r.lo) + ":" + g6(r.hi) +
                                    "': the search runs on a log scale and needs 0 < lo < hi, "
                                    "e.g. --range 0.01:1000");
  if (!std::isfinite(r.target))
    throw InputError("--target", "the target value must be a finite number");
  if (!(r.tolerance > 0.0)) throw InputError("--tolerance", "must be > 0, e.g. 1e-4");
  // Both ends must make a valid scenario: the key exists, takes a number, and the range fits it.
  for (double v : {r.lo, r.hi}) (void)apply_overrides(base, {tune_override(r.key, v)});
}

TuneOutcome tune(const Scenario& base, const TuneRequest& r,
                 const std::function<void(const std::string&)>& warn,
                 const std::function<void(const TuneStep&)>& progress,
                 const std::atomic<bool>* stop) {
  check_tune_request(base, r);
  TuneOutcome out;
  std::vector<double> solved;         // values solved so far
  std::vector<PolicyTable> controls;  // their velocity (axes and velocity only), for the warm start
  double best = std::numeric_limits<double>::infinity();

  auto evaluate = [&](double x) {
    const Scenario s = apply_overrides(base, {tune_override(r.key, x)});
    // Warm start from the nearest solved value in log value (the latest one on a tie).
    SolveOptions options;
    options.stop = stop;
    double nearest = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < solved.size(); ++i) {
      const double d = std::abs(std::log(solved[i] / x));
      if (d <= nearest) {
        nearest = d;
        options.initial_policy = &controls[i];
      }
    }
    PolicyTable t = solve_with_options(
        s, options, [&](const std::string& w) { warn(r.key + " = " + g6(x) + ": " + w); });
    if (t.report.interrupted) throw Stopped();
    TuneStep step;
    step.value = x;
    step.metric = mf_metric(t, s, r.metric);
    step.iterations = t.report.iterations;
    step.seconds = t.report.seconds;
    step.status = t.report.status;
    if (!std::isfinite(step.metric))
      throw std::runtime_error("the mean-field " + std::string(to_string(r.metric.metric)) +
                               " at " + r.key + " = " + g6(x) + " is not defined");
    solved.push_back(x);
    controls.push_back(velocity_only(t));
    if (std::abs(step.metric - r.target) < best) {  // keep the closest solve, the first on a tie
      best = std::abs(step.metric - r.target);
      out.value = x;
      out.metric = step.metric;
      out.scenario = s;
      out.policy = std::move(t);
    }
    out.history.push_back(step);
    if (progress) progress(step);
    return step.metric;
  };

  TargetSearchOptions o;
  o.log_scale = true;
  o.f_tolerance = r.tolerance;
  o.max_evaluations = r.max_evaluations;
  const TargetSearch search = find_target(evaluate, r.lo, r.hi, r.target, o);
  for (size_t i = 0; i < out.history.size(); ++i) out.history[i].phase = search.history[i].phase;
  out.status = search.status;
  out.bracket_lo = search.bracket_lo;
  out.bracket_hi = search.bracket_hi;
  out.value_text = tune_override(r.key, out.value).substr(r.key.size() + 1);
  return out;
}

std::string describe_miss(const TuneRequest& r, const TuneOutcome& o) {
  const std::string metric = to_string(r.metric.metric);
  const std::string what = "the target " + metric + " = " + g6(r.target);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const TuneStep& s : o.history) lo = std::min(lo, s.metric), hi = std::max(hi, s.metric);
  const std::string closest =
      "; the closest achievable: " + r.key + " = " + g6(o.value) + " gives " + g6(o.metric);
  switch (o.status) {
    case TargetStatus::found:
      return "";
    case TargetStatus::unreachable:
      return what + " is not reachable with " + r.key + " in [" + g6(r.lo) + ", " + g6(r.hi) +
             "]: the mean-field prediction spans [" + g6(lo) + ", " + g6(hi) + "] over " +
             std::to_string(o.history.size()) + " values" + closest +
             (r.target < lo && r.metric.metric != Metric::time_below
                  ? " (on a line the collision fraction cannot fall below about 2 d_s / L)"
                  : "") +
             "; widen --range or choose another target";
    case TargetStatus::jump:
      return what + " is bracketed by " + r.key + " in [" + g6(o.bracket_lo) + ", " +
             g6(o.bracket_hi) + "], but the mean-field prediction jumps across it there" + closest;
    case TargetStatus::exhausted:
      return what + " was not met to within " + g6(r.tolerance) + " in " +
             std::to_string(o.history.size()) + " evaluations (--max-evaluations)" + closest;
  }
  return what;
}

void write_tune(const h5::Group& g, const TuneRequest& r, const TuneOutcome& o) {
  g.set_string("key", r.key);
  g.set_string("metric", to_string(r.metric.metric));
  g.set_string("metric_units", units(r.metric.metric));
  g.set_double("target", r.target);
  g.set_double("threshold", r.metric.threshold);
  g.set_double("tolerance", r.tolerance);
  g.set_double("range_lo", r.lo);
  g.set_double("range_hi", r.hi);
  g.set_string("status", to_string(o.status));
  g.set_double("value", o.value);
  g.set_string("value_text", o.value_text);
  g.set_double("mf_metric", o.metric);
  const hsize_t n = o.history.size();
  std::vector<double> value, metric, seconds;
  std::vector<std::int64_t> iterations, converged, refine;
  for (const TuneStep& s : o.history) {
    value.push_back(s.value);
    metric.push_back(s.metric);
    seconds.push_back(s.seconds);
    iterations.push_back(s.iterations);
    converged.push_back(s.status == SolveStatus::converged ? 1 : 0);
    refine.push_back(s.phase == "refine" ? 1 : 0);
  }
  const h5::Group h = g.create_group("history");
  h.set_string("description",
               "every evaluation of the search, in order: bracketing (the range's ends, then an "
               "interior scan when needed), then Brent's method on a log scale");
  const h5::Dataset step =
      io::write_index_axis(h, "evaluation", n, 0, "evaluation of the search, in order");
  h.write("value", {n}, value, {"1", "value of " + r.key + " (its units in the config)", 0})
      .attach_scale(step, 0);
  h.write("metric", {n}, metric,
          {units(r.metric.metric), std::string("mean-field ") + to_string(r.metric.metric), 0})
      .attach_scale(step, 0);
  h.write("iterations", {n}, iterations, {"1", "fixed-point iterations of the solve", 0})
      .attach_scale(step, 0);
  h.write("seconds", {n}, seconds, {"s", "wall time of the solve", 0}).attach_scale(step, 0);
  h.write("converged", {n}, converged, {"1", "1 when the solve converged to mfg.tolerance", 0})
      .attach_scale(step, 0);
  h.write("refine", {n}, refine, {"1", "0: bracketing, 1: Brent refinement", 0})
      .attach_scale(step, 0);
}

TuneVerification verify_tune(const TuneRequest& r, const TuneOutcome& o, const RunResult& run) {
  TuneVerification v;
  v.sim = simulated_metric(run, r.metric);
  v.agrees = std::abs(v.sim.mean - o.metric) <= v.sim.ci95;
  return v;
}

void write_tune_file(const h5::Group& f, const TuneRequest& r, const TuneOutcome& o,
                     const RunResult& run, const TuneVerification& v, const std::string& command) {
  const io::StorageOptions store{o.scenario.output.compression, o.scenario.output.per_replication};
  io::write_provenance(f, "tune", {dump_yaml(o.scenario), command});
  write_tune(f, r, o);
  f.set_double("sim_metric", v.sim.mean);
  f.set_double("sim_metric_ci95", v.sim.ci95);
  f.set_int("sim_metric_defined", v.sim.defined);
  f.set_int("verified", v.agrees ? 1 : 0);
  io::write_run_floor(f, run);
  io::write_policy(f.create_group("policy"), o.policy, store.compression);
  io::write_run(f.create_group("run"), run, store);
}

}  // namespace mfswarm::study
