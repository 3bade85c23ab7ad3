// Core: Philox streams, the timing profile, error formatting.
#include <gtest/gtest.h>

#include <cmath>

#include "mfswarm/core/error.hpp"
#include "mfswarm/core/profile.hpp"
#include "mfswarm/core/rng.hpp"

namespace mfswarm {

TEST(Rng, SameKeyAndCounterGiveTheSameDraw) {
  const Rng a(7, 3), b(7, 3);
  EXPECT_EQ(a.bits(1, 2, Purpose::wind), b.bits(1, 2, Purpose::wind));
  EXPECT_NE(a.bits(1, 2, Purpose::wind), a.bits(1, 2, Purpose::fading));
  EXPECT_NE(a.bits(1, 2, Purpose::wind), Rng(7, 4).bits(1, 2, Purpose::wind));
  EXPECT_NE(a.bits(1, 2, Purpose::wind), Rng(8, 3).bits(1, 2, Purpose::wind));
}

// Seeded; 200000 normals: the sample mean has std 1/sqrt(n) = 0.0022, so |mean| < 0.011 is a
// 5-sigma bound; the sample variance has std sqrt(2/n) = 0.0032, bound 0.016.
TEST(Rng, NormalsHaveUnitMomentsWithinFiveSigma) {
  const Rng rng(1, 0);
  const int n = 200000;
  double s = 0, s2 = 0;
  for (int i = 0; i < n / 2; ++i) {
    const auto z = rng.normal2(static_cast<std::uint32_t>(i), 0, Purpose::test);
    s += z[0] + z[1];
    s2 += z[0] * z[0] + z[1] * z[1];
  }
  const double mean = s / n, var = s2 / n - mean * mean;
  EXPECT_LT(std::abs(mean), 0.011);
  EXPECT_LT(std::abs(var - 1.0), 0.016);
}

TEST(Rng, UniformsStayInsideTheOpenInterval) {
  const Rng rng(2, 0);
  double lo = 1, hi = 0;
  for (std::uint32_t i = 0; i < 100000; ++i) {
    const auto u = rng.uniform2(i, 0, Purpose::test);
    lo = std::min({lo, u[0], u[1]});
    hi = std::max({hi, u[0], u[1]});
  }
  EXPECT_GT(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_LT(lo, 1e-4);
  EXPECT_GT(hi, 1 - 1e-4);
}

TEST(Profile, AccumulatesPhasesInFirstSeenOrder) {
  Profile p;
  p.add("control", 1.0);
  p.add("sde", 2.0);
  p.add("control", 0.5);
  Profile q;
  q.add("sde", 1.0);
  p.merge(q);
  ASSERT_EQ(p.phases().size(), 2u);
  EXPECT_EQ(p.phases()[0].name, "control");
  EXPECT_DOUBLE_EQ(p.seconds("control"), 1.5);
  EXPECT_DOUBLE_EQ(p.seconds("sde"), 3.0);
  EXPECT_EQ(p.phases()[1].calls, 2);
  EXPECT_DOUBLE_EQ(p.seconds("absent"), 0.0);
}

TEST(InputError, FormatsLocationKeyAndMessage) {
  const InputError e("mfg.gamma", "value -1 is out of range; allowed: > 0", {"a.yaml", 3, 10});
  EXPECT_STREQ(e.what(), "a.yaml:3:10: mfg.gamma: value -1 is out of range; allowed: > 0");
  EXPECT_EQ(Problem({"k", "m", {"--set", 0, 0}}).str(), "--set: k: m");
}

}  // namespace mfswarm
