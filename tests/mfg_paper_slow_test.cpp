// The paper's grid (dx = 0.5 m, dt = 0.05 s, T = 40 s): the fixed point converges to 1e-6 for
// every gamma of the study, for the literal model, both w_e = 0 baseline selections and each
// coupling; and first-order upwinding shows a numerical spreading that the low-diffusion default
// does not show (docs/model.md section 12). About a minute of CPU in all, so the suite is `Slow`.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "mfswarm/mfg/solve.hpp"

namespace mfswarm {

namespace {

struct Variant {
  const char* name;
  Congestion congestion;
  double w_e;
  BaselineSelection baseline;
};

const Variant kVariants[] = {
    {"literal", Congestion::none, 1.0, BaselineSelection::min_norm},
    {"baseline min_norm", Congestion::none, 0.0, BaselineSelection::min_norm},
    {"baseline flock", Congestion::none, 0.0, BaselineSelection::flock},
    {"gust", Congestion::gust, 1.0, BaselineSelection::min_norm},
    {"collision", Congestion::collision, 1.0, BaselineSelection::min_norm},
};

}  // namespace

TEST(MfgPaperSlow, ConvergesForEveryGammaSelectionAndCoupling) {
  std::vector<double> gust_end, collision_end;  // CF(T) per gamma
  for (double gamma : {0.1, 1.0, 10.0})
    for (const Variant& v : kVariants) {
      Scenario s = paper_defaults();
      s.mfg.gamma = gamma;
      s.costs.congestion = v.congestion;
      s.costs.w_e = v.w_e;
      s.costs.baseline = v.baseline;
      const PolicyTable t = solve_mfg(s);
      std::printf(
          "gamma %5.1f %-18s %s after %3d iterations, control residual %.1e, CF %.4f -> "
          "%.4f, %.2f s\n",
          gamma, v.name, to_string(t.report.status), t.report.iterations, t.report.control_residual,
          t.collision_fraction.front(), t.collision_fraction.back(), t.report.seconds);
      EXPECT_EQ(t.report.status, SolveStatus::converged) << gamma << " " << v.name;
      EXPECT_LT(t.report.control_residual, 1e-10) << gamma << " " << v.name;
      if (v.congestion == Congestion::gust) gust_end.push_back(t.collision_fraction.back());
      if (v.congestion == Congestion::collision)
        collision_end.push_back(t.collision_fraction.back());
    }
  // docs/model.md section 12: with `gust` a higher gamma spreads the swarm further (measured CF(T)
  // 0.2448, 0.2379, 0.2312); with `collision` gamma has almost no effect (0.1091 to 0.1095).
  ASSERT_EQ(gust_end.size(), 3u);
  EXPECT_GT(gust_end[0], gust_end[1] + 0.003);
  EXPECT_GT(gust_end[1], gust_end[2] + 0.003);
  ASSERT_EQ(collision_end.size(), 3u);
  EXPECT_LT(std::abs(collision_end[0] - collision_end[2]), 0.003);
  EXPECT_LT(collision_end[2], 0.15);
}

TEST(MfgPaperSlow, UpwindSpreadsTheSwarmNumerically) {
  // docs/model.md section 12: with a first-order upwind FPK the literal model's collision fraction
  // falls from 0.25 to about 0.16 by t = 30 s, purely by numerical diffusion; WENO5 keeps the
  // physical erf(d_s / (2 sqrt(30 + eta^2 t))) = 0.2517 at 30 s.
  Scenario s = paper_defaults();
  const PolicyTable weno = solve_mfg(s);
  s.mfg.scheme = FpkScheme::upwind;
  const PolicyTable up = solve_mfg(s);
  ASSERT_EQ(up.report.status, SolveStatus::converged);
  const size_t k30 = static_cast<size_t>(std::lround(30.0 / s.mfg.dt));
  std::printf("CF(30 s): weno5 %.4f, upwind %.4f\n", weno.collision_fraction[k30],
              up.collision_fraction[k30]);
  EXPECT_NEAR(weno.collision_fraction[k30], 0.2517, 1e-3);
  EXPECT_LT(up.collision_fraction[k30], 0.20);
}

}  // namespace mfswarm
