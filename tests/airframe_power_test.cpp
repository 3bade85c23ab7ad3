// The rotary-wing power model, its loiter and its tabulated curve (airframe/*.hpp) against
// independent evaluations and brute-force scans.
#include <gtest/gtest.h>

#include <cmath>

#include "airframe_fixtures.hpp"
#include "mfswarm/airframe/flight_model.hpp"
#include "mfswarm/airframe/loiter.hpp"
#include "mfswarm/airframe/power_curve.hpp"
#include "mfswarm/airframe/rotor_power.hpp"

namespace mfswarm {
namespace {

using test::zeng;

TEST(RotorPower, MatchesTheFormulaEvaluatedIndependently) {
  // 30-digit evaluations of Zeng's eq. (12) (mpmath), and one turn at load factor 1.2.
  const RotorPower p(zeng());
  EXPECT_DOUBLE_EQ(p.hover(), 79.86 + 88.63);
  const double speeds[] = {0.0, 1.0, 4.03, 10.0, 18.3, 30.0};
  const double want[] = {168.49,
                         167.16223663006940946,
                         150.41174203429129907,
                         126.03368677372114828,
                         161.57015415632438247,
                         356.28865091975041833};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(p.power(speeds[k]), want[k], 2e-13 * want[k]);
  EXPECT_NEAR(p.power(9.0, 1.2), 143.58771980859078988, 2e-13 * 143.6);
}

TEST(RotorPower, DerivativesMatchCentralDifferences) {
  const RotorPower p(zeng());
  for (double load : {1.0, 1.3})
    for (double v : {0.5, 2.0, 4.0, 7.5, 12.0, 25.0}) {
      const double h = 1e-4;
      const PowerValue d = p.value(v, load);
      const double d1 = (p.power(v + h, load) - p.power(v - h, load)) / (2.0 * h);
      const double d2 = (p.power(v + h, load) - 2.0 * d.p + p.power(v - h, load)) / (h * h);
      EXPECT_NEAR(d.d1, d1, 1e-7 * (1.0 + std::abs(d1))) << v;
      EXPECT_NEAR(d.d2, d2, 2e-4 * (1.0 + std::abs(d2))) << v;
    }
}

TEST(RotorPower, BestEnduranceAndRangeSpeedsMatchABruteForceScan) {
  const RotorPower p(zeng());
  const RotorSpeeds s = rotor_speeds(p, 30.0);
  double best_p = 1e300, best_e = 1e300, ve = 0.0, vr = 0.0;
  for (int k = 1; k <= 3000000; ++k) {  // every 1e-5 m/s
    const double v = k * 1e-5, pw = p.power(v);
    if (pw < best_p) best_p = pw, ve = v;
    if (pw / v < best_e) best_e = pw / v, vr = v;
  }
  EXPECT_NEAR(s.endurance_speed, ve, 2e-4);  // the scan's own resolution, a flat minimum
  EXPECT_NEAR(s.endurance_power, best_p, 1e-9 * best_p);
  EXPECT_LE(s.endurance_power, best_p * (1.0 + 1e-14));
  EXPECT_NEAR(s.range_speed, vr, 2e-4);
  EXPECT_NEAR(s.range_energy, best_e, 1e-9 * best_e);
  // Zeng et al.'s figures for these parameters: about 10.2 m/s and 18.3 m/s.
  EXPECT_NEAR(s.endurance_speed, 10.2, 0.1);
  EXPECT_NEAR(s.range_speed, 18.3, 0.1);
  EXPECT_LT(s.endurance_power, 0.76 * s.hover_power);  // flying beats hovering by a quarter
}

TEST(Loiter, OrbitAverageConvergesAndItsDerivativesMatchDifferences) {
  const RotorPower p(zeng());
  const Loiter l = best_loiter(p, 30.0, 30.0);
  for (double u : {0.0, 3.0, l.speed, 14.0}) {
    const double fine = orbit_power(p, l, u, 1 << 16).p;
    EXPECT_NEAR(orbit_power(p, l, u).p, fine, 1e-9 * fine) << u;
  }
  EXPECT_NEAR(orbit_power(p, l, 0.0).p, l.power, 1e-12 * l.power);  // the circle itself
  for (double u : {0.7, 3.0, 6.5, 14.0}) {
    const double h = 1e-4;
    const PowerValue d = orbit_power(p, l, u);
    const double d1 = (orbit_power(p, l, u + h).p - orbit_power(p, l, u - h).p) / (2.0 * h);
    const double d2 = (orbit_power(p, l, u + h).p - 2.0 * d.p + orbit_power(p, l, u - h).p) / (h * h);
    EXPECT_NEAR(d.d1, d1, 1e-6 * (1.0 + std::abs(d1))) << u;
    EXPECT_NEAR(d.d2, d2, 1e-3 * (1.0 + std::abs(d2))) << u;
  }
}

TEST(Loiter, BestLoiterIsTheCheapestCircleOfItsRadius) {
  const RotorPower p(zeng());
  for (double r : {20.0, 50.0}) {
    const Loiter l = best_loiter(p, r, 30.0);
    double best = 1e300;
    for (int k = 1; k <= 300000; ++k) {
      const double v = k * 1e-4, a = v * v / (kStandardGravity * r);
      best = std::min(best, p.power(v, std::sqrt(1.0 + a * a)));
    }
    EXPECT_NEAR(l.power, best, 1e-10 * best);
    EXPECT_DOUBLE_EQ(l.acceleration, l.speed * l.speed / r);
    EXPECT_GT(l.power, rotor_speeds(p, 30.0).endurance_power);  // the turn load costs
    double ox, oy, lx, ly;
    l.offset(2.0, ox, oy);
    l.velocity(2.0, lx, ly);
    EXPECT_NEAR(std::hypot(ox, oy), r, 1e-12 * r);
    EXPECT_NEAR(ox * lx + oy * ly, 0.0, 1e-9);  // tangent
    EXPECT_NEAR(ox * ly - oy * lx, r * l.speed, 1e-9 * r * l.speed);  // counter-clockwise
  }
}

TEST(PowerCurve, InterpolatesTheExactCurveAndFindsItsShape) {
  const RotorPower p(zeng());
  const PowerCurve c([&](double v) { return p.value(v); }, 30.0, 2048);
  EXPECT_DOUBLE_EQ(c.at_rest(), p.hover());
  for (double v : {0.0, 0.0123, 1.7, 4.05, 9.99, 21.3, 29.999}) {
    const PowerValue e = p.value(v), t = c.delta(v);
    EXPECT_NEAR(t.p, e.p - p.hover(), 1e-10 * p.hover()) << v;
    EXPECT_NEAR(t.d1, e.d1, 1e-8 * (1.0 + std::abs(e.d1))) << v;
    EXPECT_NEAR(t.d2, e.d2, 1e-5 * (1.0 + std::abs(e.d2))) << v;
  }
  // Concave up to the inflection at 4.065 m/s (30-digit root of P''), convex beyond.
  EXPECT_TRUE(c.shape_problem().empty());
  EXPECT_NEAR(c.concave_end(), 4.0650, 2e-3);
  EXPECT_LT(c.delta(c.concave_end() - 1e-3).d2, 0.0);
  EXPECT_GT(c.delta(c.concave_end() + 1e-3).d2, 0.0);
  EXPECT_NEAR(c.least_power(), rotor_speeds(p, 30.0).endurance_power, 1e-12 * 126.0);
}

TEST(FlightModel, AConvexLoiterAndWhatATightOneAndAFastOneAreRefusedFor) {
  AirframeSpec a = zeng();
  const FlightModel ok(a, 1.0);
  EXPECT_TRUE(ok.problems().empty());
  EXPECT_FALSE(ok.relaxed());
  EXPECT_DOUBLE_EQ(ok.curve().concave_end(), 0.0);
  EXPECT_NEAR(ok.speed_cap(), 30.0 - ok.loiter().speed, 1e-12);
  EXPECT_NEAR(ok.hold_power(), ok.loiter().power, 1e-9 * ok.loiter().power);

  a.loiter_radius = 15.0;  // its orbit average is not convex between 4.5 and 7.9 m/s
  const auto tight = FlightModel(a, 1.0).problems();
  ASSERT_EQ(tight.size(), 1u);
  EXPECT_EQ(tight[0].key, "airframe.loiter_radius");
  // The radius it names is convex, and a little less is not.
  const double named = std::stod(tight[0].message.substr(tight[0].message.find("at least ") + 9));
  a.loiter_radius = named;
  EXPECT_TRUE(FlightModel(a, 1.0).problems().empty()) << named;
  a.loiter_radius = named - 1.0;
  EXPECT_FALSE(FlightModel(a, 1.0).problems().empty()) << named;

  a = zeng();
  a.max_acceleration = 2.0;  // the 30 m loiter turns at 2.9 m/s^2
  const auto slow = FlightModel(a, 1.0).problems();
  ASSERT_EQ(slow.size(), 1u);
  EXPECT_EQ(slow[0].key, "airframe.max_acceleration");
  a = zeng();
  a.max_airspeed = 9.0;  // slower than the loiter itself
  EXPECT_EQ(FlightModel(a, 1.0).problems().at(0).key, "airframe.loiter_radius");

  a = zeng();
  a.loiter_radius = 0.0;  // hovering: Zeng's curve itself, concave near hover
  const FlightModel hover(a, 1.0);
  EXPECT_TRUE(hover.problems().empty());
  EXPECT_TRUE(hover.relaxed());
  EXPECT_DOUBLE_EQ(hover.hold_power(), 168.49);
  EXPECT_DOUBLE_EQ(hover.speed_cap(), 30.0);

  a.model = AirframeModel::kinetic;
  const FlightModel kinetic(a, 2.0);
  EXPECT_TRUE(kinetic.problems().empty());
  EXPECT_DOUBLE_EQ(kinetic.flight_power(3.0, 4.0), 25.0);  // 1/2 a_m |v|^2
  EXPECT_DOUBLE_EQ(kinetic.hold_power(), 0.0);
  EXPECT_TRUE(std::isinf(kinetic.speed_cap()));
}

}  // namespace
}  // namespace mfswarm
