#pragma once
// Flies the same scenario (same seed) with a full-resolution policy table and with the table as a
// policy file stores it, and expects the time-averaged collision fraction of the stored one within
// the 95% CI of the full one's. Returns both runs (full, stored).
#include <gtest/gtest.h>

#include <cstdio>
#include <utility>

#include "mfswarm/sim/simulate.hpp"

namespace mfswarm::test {

inline std::pair<RunResult, RunResult> fly_full_and_stored(const Scenario& s,
                                                           const PolicyTable& full,
                                                           const PolicyTable& stored) {
  SimOptions o;
  o.threads = 2;
  std::pair<RunResult, RunResult> r{simulate(s, &full, o), simulate(s, &stored, o)};
  const Summary& cf = *r.first.find_summary("time_avg_collision_fraction");
  const Summary& cs = *r.second.find_summary("time_avg_collision_fraction");
  std::printf("time-averaged collision fraction: full %.5f +- %.5f, stored %.5f +- %.5f\n", cf.mean,
              cf.ci95, cs.mean, cs.ci95);
  EXPECT_NEAR(cs.mean, cf.mean, cf.ci95);
  return r;
}

}  // namespace mfswarm::test
