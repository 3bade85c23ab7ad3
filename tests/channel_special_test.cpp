// Channel: the exponential integral E1 and the Gauss rules.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mfswarm/channel/special.hpp"

namespace mfswarm {

// Reference values: mpmath's e1 at 30 digits.
TEST(ExpintE1, MatchesReferenceValues) {
  struct Case {
    double x, e1, scaled;  // x, E1(x), e^x E1(x)
  };
  const Case cases[] = {
      {1e-10, 22.448635265138923980, 22.448635267383787506},
      {1e-3, 6.331539364136149332, 6.337874070325487977},
      {0.5, 0.55977359477616081175, 0.92291063248373046883},
      {1.0, 0.21938393439552027368, 0.59634736232319407434},
      {1.5, 0.1000195824066326519, 0.44825666929158295392},
      {2.0, 0.048900510708061119567, 0.3613286168882225847},
      {10.0, 4.1569689296853242774e-6, 0.091563333939788081876},
      {50.0, 3.7832640295504590187e-24, 0.019615109930114870365},
      {700.0, 1.4065187662340329228e-307, 0.0014265364183008866918},
  };
  for (const Case& c : cases) {
    EXPECT_NEAR(expint_e1(c.x), c.e1, 2e-15 * c.e1) << "x=" << c.x;
    EXPECT_NEAR(expint_e1_scaled(c.x), c.scaled, 2e-15 * c.scaled) << "x=" << c.x;
  }
  // 800: E1 underflows to 0 (4.6e-351), the scaled value does not.
  EXPECT_NEAR(expint_e1_scaled(800.0), 0.0012484413916743503273, 2e-15 * 0.00125);
  EXPECT_EQ(expint_e1(800.0), 0.0);
}

TEST(ExpintE1, EdgeValues) {
  EXPECT_TRUE(std::isinf(expint_e1(0.0)));
  EXPECT_TRUE(std::isnan(expint_e1(-1.0)));
  EXPECT_EQ(expint_e1_scaled(INFINITY), 0.0);
  // e^x E1(x) -> 1/x (1 - 1/x + 2/x^2 - ...) as x -> inf.
  const double x = 1e8;
  EXPECT_NEAR(expint_e1_scaled(x), (1.0 - 1.0 / x) / x, 1e-15 / x);
}

// E1(x) = -Ei(-x) with libstdc++'s std::expint; the two agree to its accuracy across the switch
// point x = 1 between the series and the continued fraction.
TEST(ExpintE1, AgreesWithStdExpint) {
  for (double x = 0.01; x < 60.0; x *= 1.07) {
    const double ref = -std::expint(-x);
    EXPECT_NEAR(expint_e1(x), ref, 2e-15 * ref) << "x=" << x;
  }
}

// Independent check by quadrature: with g = e^t, e^(1/a) E1(1/a) = int_0^inf ln(1 + a g) e^(-g) dg
// = int ln(1 + a e^t) exp(-e^t) e^t dt over the real line. The integrand is smooth and decays like
// a e^(2t) to the left and doubly exponentially to the right, so the trapezoid rule with step 0.01
// on [-60, 5] converges far below the 1e-12 relative tolerance.
TEST(ExpintE1, ScaledMatchesRayleighIntegral) {
  for (double a : {1e-3, 0.1, 1.0, 10.0, 1e3, 1e6, 1e9}) {
    const double h = 0.01;
    double sum = 0.0;
    for (double t = -60.0; t <= 5.0; t += h)
      sum += std::log1p(a * std::exp(t)) * std::exp(t - std::exp(t));
    sum *= h;
    EXPECT_NEAR(expint_e1_scaled(1.0 / a), sum, 1e-12 * sum) << "a=" << a;
  }
}

// Gauss–Hermite (standard normal): weights sum to 1, symmetric nodes, E[Z^k] = (k-1)!! for even
// k <= 2n - 1 and 0 for odd k, to round-off relative to the moment.
TEST(GaussRules, HermiteIntegratesNormalMoments) {
  for (int n : {1, 2, 5, 20, 40, 64}) {
    const QuadratureRule q = gauss_hermite_normal(n);
    ASSERT_EQ(q.n, n);
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(q.x[i], -q.x[n - 1 - i], 1e-13);
      EXPECT_GT(q.w[i], 0.0);
      if (i > 0) {
        EXPECT_GT(q.x[i], q.x[i - 1]);
      }
    }
    double moment = 1.0;  // (k-1)!!
    for (int k = 0; k <= std::min(2 * n - 1, 24); ++k) {
      double s = 0.0;
      for (int i = 0; i < n; ++i) s += q.w[i] * std::pow(q.x[i], k);
      const double want = k % 2 == 1 ? 0.0 : moment;
      EXPECT_NEAR(s, want, 1e-12 * std::max(1.0, moment)) << "n=" << n << " k=" << k;
      if (k % 2 == 1) moment *= k;  // E[Z^(k+1)] = k E[Z^(k-1)]
    }
  }
}

// Gauss–Legendre (uniform on [0, 1]): E[U^k] = 1/(k+1) for k <= 2n - 1.
TEST(GaussRules, LegendreIntegratesUniformMoments) {
  for (int n : {1, 2, 5, 16, 40, 64}) {
    const QuadratureRule q = gauss_legendre_unit(n);
    ASSERT_EQ(q.n, n);
    for (int i = 0; i < n; ++i) {
      EXPECT_GT(q.x[i], 0.0);
      EXPECT_LT(q.x[i], 1.0);
      EXPECT_NEAR(q.x[i], 1.0 - q.x[n - 1 - i], 1e-15);
    }
    for (int k = 0; k <= 2 * n - 1; ++k) {
      double s = 0.0;
      for (int i = 0; i < n; ++i) s += q.w[i] * std::pow(q.x[i], k);
      EXPECT_NEAR(s, 1.0 / (k + 1), 1e-14) << "n=" << n << " k=" << k;
    }
  }
}

}  // namespace mfswarm
