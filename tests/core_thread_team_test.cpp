// ThreadTeam: every member runs every job once, hand-overs survive sleeping members, and a job
// runs in the caller's floating-point mode on every member; parallel_all_of reads every part.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

#include "mfswarm/core/thread_team.hpp"

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace mfswarm {
namespace {

TEST(ThreadTeam, EveryMemberRunsEveryJobOnce) {
  for (int threads : {1, 2, 3}) {
    ThreadTeam team(threads);
    ASSERT_EQ(team.size(), threads);
    std::vector<int> runs(threads, 0);
    for (int job = 0; job < 2000; ++job) team.each([&](int t) { ++runs[t]; });
    for (int t = 0; t < threads; ++t) EXPECT_EQ(runs[t], 2000) << threads << " threads";
  }
}

TEST(ThreadTeam, HandsOverAfterTheMembersHaveFallenAsleep) {
  // Pauses longer than the spin make every hand-over go through the condition variables, in both
  // directions (the caller's job outlasts the member's, then the member's outlasts the caller's).
  ThreadTeam team(2);
  std::atomic<int> sum{0};
  const auto pause = ThreadTeam::kSpin * 3;
  for (int job = 0; job < 20; ++job) {
    std::this_thread::sleep_for(pause);
    team.each([&](int t) {
      if (t == job % 2) std::this_thread::sleep_for(pause);
      sum += t + 1;
    });
  }
  EXPECT_EQ(sum.load(), 20 * 3);
}

#if defined(__SSE2__)
TEST(ThreadTeam, MembersRunInTheCallersFloatingPointMode) {
  // With flush-to-zero on the caller, a subnormal product is zero on every member, so a job's
  // bits do not depend on which member ran it.
  ThreadTeam team(2);
  const unsigned saved = _mm_getcsr();
  volatile double tiny = 1e-300, scale = 1e-10;  // product 1e-310 is subnormal
  double seen[2] = {-1.0, -1.0};
  _mm_setcsr(saved | 0x8040);  // FTZ | DAZ
  team.each([&](int t) { seen[t] = tiny * scale; });
  _mm_setcsr(saved);
  EXPECT_EQ(seen[0], 0.0);
  EXPECT_EQ(seen[1], 0.0);
  team.each([&](int t) { seen[t] = tiny * scale; });
  EXPECT_GT(seen[0], 0.0);
  EXPECT_GT(seen[1], 0.0);
}
#endif

TEST(ParallelAllOf, FindsTheOneFailingValueWhereverItIsForAnyThreadCount) {
  // Above the serial cut (2^20 values) the scan is split; each thread's part must be read whole.
  const std::size_t n = (std::size_t{1} << 20) + 7;
  std::vector<double> f(n, 1.0);
  auto finite = [](double x) { return std::isfinite(x); };
  for (int threads : {1, 2, 3}) EXPECT_TRUE(parallel_all_of(f.data(), n, threads, finite));
  for (std::size_t at : {std::size_t{0}, n / 2 - 1, n / 2, n - 1}) {
    f[at] = std::nan("");
    for (int threads : {1, 2, 3})
      EXPECT_FALSE(parallel_all_of(f.data(), n, threads, finite)) << at << " " << threads;
    f[at] = 1.0;
  }
}

}  // namespace
}  // namespace mfswarm
