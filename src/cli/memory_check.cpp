#include "cli/memory_check.hpp"

#include <algorithm>
#include <cstdlib>
#include <iostream>

#include "cli/ranks.hpp"
#include "mfswarm/core/error.hpp"

namespace mfswarm::cli {

void check_memory(const Scenario& s, const Work& w, bool quiet) {
  const study::MemoryNeed need = study::memory_need(s, w, ranks::local_size());
  if (!quiet) std::cerr << memory_line(need.estimate, need.limit) << '\n';
  study::enforce_fit(s, w, need);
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
