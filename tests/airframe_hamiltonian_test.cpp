// The Hamiltonian seam's per-cell minimisation (airframe/hamiltonian.hpp) against brute force
// over a fine speed grid: convex (a loiter's curve), non-convex (hovering) and at a jump of V*.
#include <gtest/gtest.h>

#include <cmath>

#include "airframe_fixtures.hpp"
#include "mfswarm/airframe/hamiltonian.hpp"

namespace mfswarm {
namespace {

using test::zeng;

// min over [0, cap] of k dPi(V) + q V^2 / 2 - omega V: every 1e-5 of the cap, then bisection of
// its derivative between the best node's neighbours (a value scan alone locates a minimum only
// to the square root of the rounding); V = 0 is a node.
SpeedMin brute(const PowerCurve& c, double k, double q, double omega) {
  auto phi = [&](double v) { return k * c.delta(v).p + 0.5 * q * v * v - omega * v; };
  auto slope = [&](double v) { return k * c.delta(v).d1 + q * v - omega; };
  const int n = 100000;
  const double h = c.cap() / n;
  int best = 0;
  for (int j = 1; j <= n; ++j)
    if (phi(j * h) < phi(best * h)) best = j;
  double a = std::max(0, best - 1) * h, b = std::min(n, best + 1) * h;
  double v = best * h;
  if (slope(a) < 0.0 && slope(b) > 0.0) {
    for (int it = 0; it < 200 && b - a > 4e-16 * b; ++it) {
      const double m = 0.5 * (a + b);
      (slope(m) < 0.0 ? a : b) = m;
    }
    v = phi(0.5 * (a + b)) <= phi(v) ? 0.5 * (a + b) : v;
  }
  return {v, phi(v)};
}

void expect_brute(const Hamiltonian& h, const PowerCurve& c, double k, double q, double omega) {
  const SpeedMin s = h.speed(k, q, omega), b = brute(c, k, q, omega);
  const double scale = std::abs(b.value) + 1e-300;
  EXPECT_LE(s.value, b.value + 1e-12 * scale) << "k " << k << " q " << q << " omega " << omega;
  EXPECT_NEAR(s.value, b.value, 1e-9 * scale) << "k " << k << " q " << q << " omega " << omega;
  EXPECT_NEAR(s.speed, b.speed, 1e-9 * std::max(b.speed, 1e-3))
      << "k " << k << " q " << q << " omega " << omega;
}

TEST(Hamiltonian, ConvexCurveMatchesBruteForce) {
  const FlightModel f(zeng(30.0), 1.0);
  const auto h = make_hamiltonian(f);
  ASSERT_FALSE(h->closed_form());
  for (double k : {0.05, 0.3, 3.0})
    for (double q : {0.0, 0.2, 5.0})
      for (double omega : {1e-4, 0.01, 0.3, 2.0, 20.0, 400.0}) expect_brute(*h, f.curve(), k, q, omega);
}

TEST(Hamiltonian, NonConvexCurveMatchesBruteForce) {
  // Hovering: Zeng's curve is concave below 4.07 m/s, so phi is concave near V = 0 whenever
  // q < 2.7 k; the global minimum is at 0 or on the convex branch, never a local one elsewhere.
  const FlightModel f(zeng(0.0), 1.0);
  const auto h = make_hamiltonian(f);
  for (double k : {0.1, 0.3, 1.0})
    for (double q : {0.0, 0.05, 0.5, 2.0, 10.0})
      for (double omega : {0.0, 1e-3, 0.1, 1.0, 5.0, 60.0}) expect_brute(*h, f.curve(), k, q, omega);
}

TEST(Hamiltonian, AtAJumpTheVelocityReversesAtItsDitheringSpeed) {
  // Hovering with weak flocking: k Pi''(0) + q < 0, so phi is concave next to V = 0 and already
  // negative there at omega = 0; the envelope is flat up to phi_0's minimum V_m, the speed the
  // relaxed control dithers at. u* leaps from -V_m to +V_m as w passes through 0.
  const FlightModel f(zeng(0.0), 1.0);
  const auto h = make_hamiltonian(f);
  const double k = 0.3, q = 0.5;
  ASSERT_LT(k * f.curve().curvature_at_rest() + q, 0.0);
  const HoldPoint j = h->hold(k, q, 3.0);  // holding against 3 m/s: inside the flat envelope
  ASSERT_TRUE(j.exists);
  EXPECT_EQ(j.slope, 0.0);
  EXPECT_LT(j.value, 0.0);
  const SpeedMin s0 = h->speed(k, q, 1e-12);
  EXPECT_GT(s0.speed, 4.0);  // beyond the inflection, on the convex branch
  EXPECT_NEAR(s0.value, j.value, 1e-9 * std::abs(j.value));
  for (double omega : {0.0, 1e-9, 1e-6, 1e-3}) expect_brute(*h, f.curve(), k, q, omega);
  double ux, uy;
  EXPECT_NEAR(h->minimise(k, q, 0.0, 0.0, ux, uy), s0.value, 1e-9);  // w = 0: the tie, u* = 0
  EXPECT_EQ(ux, 0.0);
  h->minimise(k, q, -1e-9, 0.0, ux, uy);
  EXPECT_LT(ux, -4.0);
  h->minimise(k, q, 1e-9, 0.0, ux, uy);
  EXPECT_GT(ux, 4.0);
  // A hold speed beyond V_m holds where V* reaches it.
  const HoldPoint far = h->hold(k, q, 2.0 * s0.speed);
  EXPECT_GT(far.slope, 0.0);
  EXPECT_NEAR(h->speed(k, q, far.slope).speed, 2.0 * s0.speed, 1e-9 * s0.speed);
  // Strong flocking makes phi convex again: V* rises from 0 continuously.
  EXPECT_NEAR(h->speed(k, 3.0, 1e-6).speed, 1e-6 / (k * f.curve().curvature_at_rest() + 3.0),
              1e-9 * 1e-6);
}

TEST(Hamiltonian, HoldSlopeIsWhereTheSpeedReachesTheHold) {
  const FlightModel f(zeng(30.0), 1.0);
  const auto h = make_hamiltonian(f);
  for (double v : {0.5, 3.0, 12.0}) {
    const HoldPoint p = h->hold(0.3, 1.0, v);
    ASSERT_TRUE(p.exists);
    EXPECT_NEAR(h->speed(0.3, 1.0, p.slope).speed, v, 1e-10 * v);
    EXPECT_NEAR(p.value, h->speed(0.3, 1.0, p.slope).value, 1e-10 * std::abs(p.value));
  }
  EXPECT_FALSE(h->hold(0.3, 1.0, f.speed_cap() * 1.01).exists);  // cannot hold against it
}

TEST(Hamiltonian, ClosedFormIsPropositionOne) {
  AirframeSpec a = zeng(30.0);
  a.model = AirframeModel::kinetic;
  const FlightModel f(a, 1.0);
  const auto h = make_hamiltonian(f);
  ASSERT_TRUE(h->closed_form());
  const EnergyWeights w = h->solver_weights(1.0, 3.4);
  EXPECT_DOUBLE_EQ(w.k, 0.0);
  EXPECT_DOUBLE_EQ(w.a, 1.0 * 1.0 / 3.4);
  const SpeedMin s = h->speed(0.0, 0.7, 0.35);
  EXPECT_DOUBLE_EQ(s.speed, 0.35 / 0.7);
  EXPECT_DOUBLE_EQ(s.value, -0.5 * 0.35 * 0.35 / 0.7);
  double ux, uy;
  h->minimise(0.0, 2.0, 0.6, -0.8, ux, uy);
  EXPECT_DOUBLE_EQ(ux, 0.3);
  EXPECT_DOUBLE_EQ(uy, -0.4);
}

TEST(Hamiltonian, MinimiserPointsAlongWAndCurvaturesAreTheRunningCosts) {
  const FlightModel f(zeng(30.0), 1.0);
  const auto h = make_hamiltonian(f);
  double ux, uy;
  const double value = h->minimise(0.3, 1.0, 3.0, 4.0, ux, uy);
  const SpeedMin s = h->speed(0.3, 1.0, 5.0);
  EXPECT_NEAR(ux, 0.6 * s.speed, 1e-15);
  EXPECT_NEAR(uy, 0.8 * s.speed, 1e-15);
  EXPECT_DOUBLE_EQ(value, s.value);
  EXPECT_NEAR(h->running(0.3, 1.0, s.speed) - 5.0 * s.speed, s.value, 1e-12);
  // The radial curvature is the second difference of the running cost.
  const double v = 4.0, e = 1e-4;
  const double d2 = (h->running(0.3, 1.0, v + e) - 2.0 * h->running(0.3, 1.0, v) +
                     h->running(0.3, 1.0, v - e)) / (e * e);
  EXPECT_NEAR(h->curvature(0.3, 1.0, v).radial, d2, 1e-5 * d2);
}

}  // namespace
}  // namespace mfswarm
