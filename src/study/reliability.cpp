#include "mfswarm/study/reliability.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "mfswarm/core/error.hpp"
#include "mfswarm/sim/simulate.hpp"

namespace mfswarm::study {
namespace {

constexpr Metric kMetrics[] = {Metric::time_avg_collision_fraction,
                               Metric::final_collision_fraction, Metric::time_below};

}  // namespace

const char* to_string(Metric m) {
  switch (m) {
    case Metric::time_avg_collision_fraction:
      return "time_avg_collision_fraction";
    case Metric::final_collision_fraction:
      return "final_collision_fraction";
    case Metric::time_below:
      return "time_below";
  }
  return "?";
}

const char* units(Metric m) { return m == Metric::time_below ? "s" : "1"; }

Metric parse_metric(const std::string& key, const std::string& name) {
  std::string allowed;
  for (Metric m : kMetrics) {
    if (name == to_string(m)) return m;
    allowed += std::string(allowed.empty() ? "" : ", ") + to_string(m);
  }
  throw InputError(key, "unknown metric '" + name + "'; allowed: " + allowed);
}

double metric_of_series(const double* c, const UniformAxis& time, const MetricSpec& m) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0, last = nan;
  int counted = 0, last_k = -1;
  int above_k = -1;  // last counted sample at or above the threshold
  for (int k = 0; k < time.size; ++k) {
    if (std::isnan(c[k])) continue;
    sum += c[k];
    ++counted;
    last = c[k];
    last_k = k;
    if (c[k] >= m.threshold) above_k = k;
  }
  if (counted == 0) return nan;
  switch (m.metric) {
    case Metric::time_avg_collision_fraction:
      return sum / counted;
    case Metric::final_collision_fraction:
      return last;
    case Metric::time_below: {
      if (above_k < 0) return time.at(0);
      if (above_k == last_k) return time.at(last_k);  // not below by T: capped at T
      int next = above_k + 1;
      while (std::isnan(c[next])) ++next;  // the next counted sample, below the threshold
      const double w = (c[above_k] - m.threshold) / (c[above_k] - c[next]);
      return time.at(above_k) + w * (time.at(next) - time.at(above_k));
    }
  }
  return nan;
}

double mf_metric(const PolicyTable& policy, const Scenario& s, const MetricSpec& m) {
  // The run's sample times, as the simulator takes them (StepParams::make).
  const int steps = std::max(0, static_cast<int>(std::lround(s.horizon / s.sim.dt)));
  const UniformAxis time{0.0, s.sim.dt, steps + 1};
  std::vector<double> c = mf_collision_prediction(&policy, time);
  if (c.empty()) throw std::invalid_argument("mf_metric: the policy has no collision prediction");
  const int every = std::max(1, s.sim.collision_every);
  for (int k = 0; k < time.size; ++k)
    if (k % every != 0) c[k] = std::numeric_limits<double>::quiet_NaN();
  return metric_of_series(c.data(), time, m);
}

MeanCi simulated_metric(const RunResult& run, const MetricSpec& m) {
  const Series* c = run.find_series("collision_fraction");
  if (c == nullptr || c->per_replication.empty())
    throw std::invalid_argument("simulated_metric: the run has no per-replication collisions");
  const int nt = run.time.size;
  std::vector<double> per(static_cast<size_t>(run.replications));
  for (int r = 0; r < run.replications; ++r)
    per[r] = metric_of_series(c->per_replication.data() + static_cast<size_t>(r) * nt, run.time, m);
  return mean_ci(per.data(), run.replications);
}

}  // namespace mfswarm::study
