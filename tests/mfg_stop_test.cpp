// SolveOptions::stop (Ctrl-C in the CLI and the Python module): a solve whose flag turns true
// stops at its next time level and returns an incomplete table marked interrupted; a flag that
// stays false changes nothing, bit for bit.
#include <gtest/gtest.h>

#include <atomic>
#include <vector>

#include "mfswarm/mfg/solve.hpp"

namespace mfswarm {
namespace {

Scenario stop_case() {
  Scenario s = paper_defaults();
  s.mfg.dx = 1.0;
  s.mfg.dt = 0.1;
  return s;
}

TEST(MfgStop, FlagSetBeforeTheSolveStopsItBeforeTheFirstIteration) {
  std::atomic<bool> stop{true};
  SolveOptions o;
  o.stop = &stop;
  int calls = 0;
  o.progress = [&](int, double, double) { ++calls; };
  const PolicyTable t = solve_mfg(stop_case(), o);
  EXPECT_TRUE(t.report.interrupted);
  EXPECT_EQ(t.report.iterations, 0);
  EXPECT_EQ(calls, 0);
  EXPECT_TRUE(t.velocity.empty());  // nothing that could pass for a table
  EXPECT_TRUE(t.density.empty());
}

TEST(MfgStop, FlagSetDuringTheIterationStopsAtTheNextLevel) {
  for (int dims : {1, 2}) {
    Scenario s = stop_case();
    if (dims == 2) {  // a small plane: 60 x 60 m on 2 m cells over 10 s
      s.geometry.dims = 2;
      s.geometry.x_max = s.geometry.y_max = 60.0;
      s.users.center_x = s.users.center_y = 30.0;
      s.users.extent = 20.0;
      s.initial.mean_x = 40.0;
      s.initial.mean_y = 30.0;
      s.mfg.dx = 2.0;
      s.horizon = 10.0;
    }
    std::atomic<bool> stop{false};
    SolveOptions o;
    o.stop = &stop;
    int calls = 0;
    o.progress = [&](int it, double, double) {
      ++calls;
      if (it == 2) stop = true;
    };
    const PolicyTable t = solve_mfg(s, o);
    EXPECT_TRUE(t.report.interrupted) << dims;
    EXPECT_EQ(t.report.iterations, 2) << dims;
    EXPECT_EQ(calls, 2) << dims;  // the third iteration's sweeps stopped at their first level
    EXPECT_TRUE(t.velocity.empty()) << dims;
  }
}

TEST(MfgStop, StoppedCoarseGridSkipsTheFineOne) {
  Scenario s = stop_case();
  s.mfg.coarse_grids = 1;
  std::atomic<bool> stop{false};
  SolveOptions o;
  o.stop = &stop;
  std::vector<double> grids;
  o.on_grid = [&](double dx) { grids.push_back(dx); };
  o.progress = [&](int, double, double) { stop = true; };
  const PolicyTable t = solve_mfg(s, o);
  EXPECT_TRUE(t.report.interrupted);
  EXPECT_EQ(grids, std::vector<double>{2.0});  // the 1 m grid never started
}

TEST(MfgStop, FlagThatStaysFalseChangesNothing) {
  const Scenario s = stop_case();
  std::atomic<bool> stop{false};
  SolveOptions o;
  o.stop = &stop;
  const PolicyTable a = solve_mfg(s);
  const PolicyTable b = solve_mfg(s, o);
  EXPECT_FALSE(b.report.interrupted);
  EXPECT_EQ(a.report.status, SolveStatus::converged);
  EXPECT_EQ(a.report.iterations, b.report.iterations);
  EXPECT_EQ(a.velocity, b.velocity);  // bit for bit
  EXPECT_EQ(a.density, b.density);
  EXPECT_EQ(a.value, b.value);
}

}  // namespace
}  // namespace mfswarm
