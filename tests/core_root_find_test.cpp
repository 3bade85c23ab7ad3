// The target search of `mfswarm tune` (root_find.hpp) on functions whose answer is known.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "mfswarm/core/root_find.hpp"

namespace mfswarm {
namespace {

TargetSearchOptions tight(double f_tolerance) {
  TargetSearchOptions o;
  o.f_tolerance = f_tolerance;
  return o;
}

TEST(RootFind, FindsAnIncreasingFunctionsTargetInFewEvaluations) {
  // log10 x = 1 at x = 10; f is linear in u = ln x, so the secant step lands on it at once.
  const TargetSearch r =
      find_target([](double x) { return std::log10(x); }, 0.01, 1000.0, 1.0, tight(1e-12));
  ASSERT_EQ(r.status, TargetStatus::found);
  EXPECT_NEAR(r.x, 10.0, 1e-10);
  EXPECT_LE(r.history.size(), 4u);
}

TEST(RootFind, BrentBeatsBisectionOnASmoothDecreasingFunction) {
  // 1 / (1 + x) = 0.3 at x = 7/3. Bisection in u over 11.5 units would need ~40 evaluations for
  // |f - target| <= 1e-12; Brent's superlinear steps need far fewer.
  const TargetSearch r =
      find_target([](double x) { return 1.0 / (1.0 + x); }, 0.01, 1000.0, 0.3, tight(1e-12));
  ASSERT_EQ(r.status, TargetStatus::found);
  EXPECT_NEAR(r.x, 7.0 / 3.0, 1e-10);
  EXPECT_NEAR(r.f, 0.3, 1e-12);
  EXPECT_LE(r.history.size(), 14u);
  EXPECT_EQ(r.history.front().phase, "bracket");
  EXPECT_EQ(r.history.back().phase, "refine");
}

TEST(RootFind, ScansTheInteriorOfANonMonotoneFunctionOnALinearScale) {
  // x^3 - 2x = 0.5 on [-1, 3]: both ends lie above the target; roots at -0.2586 and 1.5257.
  TargetSearchOptions o = tight(1e-12);
  o.log_scale = false;
  const TargetSearch r =
      find_target([](double x) { return x * x * x - 2.0 * x; }, -1.0, 3.0, 0.5, o);
  ASSERT_EQ(r.status, TargetStatus::found);
  EXPECT_NEAR(r.x * r.x * r.x - 2.0 * r.x, 0.5, 1e-12);
  EXPECT_NEAR(r.x, -0.25865202250415, 1e-9);  // the first bracket from below
}

TEST(RootFind, ReportsATargetBelowTheFloorAndAboveTheCeilingWithTheClosestValue) {
  // 0.02 + 0.23 / (1 + x): falls from 0.25 towards its floor 0.02.
  auto f = [](double x) { return 0.02 + 0.23 / (1.0 + x); };
  const TargetSearch below = find_target(f, 0.01, 1000.0, 0.01);
  EXPECT_EQ(below.status, TargetStatus::unreachable);
  EXPECT_DOUBLE_EQ(below.x, 1000.0);
  EXPECT_NEAR(below.f, f(1000.0), 1e-15);
  const TargetSearch above = find_target(f, 0.01, 1000.0, 0.3);
  EXPECT_EQ(above.status, TargetStatus::unreachable);
  EXPECT_DOUBLE_EQ(above.x, 0.01);
  // 5 decades at 2 points per decade: the ends and 9 interior points.
  EXPECT_EQ(above.history.size(), 11u);
}

TEST(RootFind, AcceptsAnEndThatMeetsTheTarget) {
  const TargetSearch r = find_target([](double x) { return x; }, 1.0, 2.0, 1.0 + 1e-6);
  ASSERT_EQ(r.status, TargetStatus::found);
  EXPECT_EQ(r.x, 1.0);
  EXPECT_EQ(r.history.size(), 1u);
}

TEST(RootFind, ReportsAJumpAcrossTheTarget) {
  // A step at x = 2: bracketed, never met; the bracket closes on the step.
  const TargetSearch r =
      find_target([](double x) { return x < 2.0 ? 1.0 : 0.0; }, 0.01, 1000.0, 0.5);
  ASSERT_EQ(r.status, TargetStatus::jump);
  EXPECT_LE(r.bracket_lo, 2.0);
  EXPECT_GE(r.bracket_hi, 2.0);
  EXPECT_NEAR(r.x, 2.0, 1e-8);
  EXPECT_LT(r.history.size(), 60u);
}

TEST(RootFind, StopsAtTheEvaluationBudget) {
  TargetSearchOptions o = tight(1e-15);
  o.max_evaluations = 4;
  const TargetSearch r =
      find_target([](double x) { return std::tanh(x - 3.0); }, 0.01, 1000.0, 0.2, o);
  EXPECT_EQ(r.status, TargetStatus::exhausted);
  EXPECT_EQ(r.history.size(), 4u);
}

TEST(RootFind, IsDeterministic) {
  auto f = [](double x) { return std::exp(-0.3 * x) + 0.1 * std::sin(x); };
  const TargetSearch a = find_target(f, 0.01, 100.0, 0.4, tight(1e-9));
  const TargetSearch b = find_target(f, 0.01, 100.0, 0.4, tight(1e-9));
  ASSERT_EQ(a.history.size(), b.history.size());
  for (size_t i = 0; i < a.history.size(); ++i) {
    EXPECT_EQ(a.history[i].x, b.history[i].x);
    EXPECT_EQ(a.history[i].f, b.history[i].f);
  }
  EXPECT_EQ(a.status, TargetStatus::found);
}

TEST(RootFind, RejectsBadRangesAndNonFiniteValues) {
  auto id = [](double x) { return x; };
  EXPECT_THROW(find_target(id, 2.0, 1.0, 1.5), std::invalid_argument);
  EXPECT_THROW(find_target(id, 0.0, 1.0, 0.5), std::invalid_argument);
  EXPECT_THROW(find_target(id, 1.0, 2.0, std::nan("")), std::invalid_argument);
  EXPECT_THROW(find_target([](double) { return std::nan(""); }, 1.0, 2.0, 0.5), std::domain_error);
}

}  // namespace
}  // namespace mfswarm
