// The collision functional and the `collision` coupling's kernel to O(dx^4): each against its
// brute-force twin, against the closed forms of a Gaussian at the shipped cells
// (configs/paper.yaml, configs/paper_plane.yaml), the error's order over dx, dx / 2, dx / 4 on the
// line and in the plane, and the sharpened kernel's positive semidefiniteness (the coupling's
// monotonicity).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "mfswarm/config/load.hpp"
#include "mfswarm/core/fft_convolution.hpp"
#include "mfswarm/core/units.hpp"
#include "mfswarm/mfg/collision.hpp"
#include "mfswarm/mfg/convolution.hpp"
#include "mfswarm/mfg/fixed_point.hpp"
#include "mfswarm/mfg/grid.hpp"
#include "mfswarm/mfg/sharpen.hpp"
#include "mfswarm/mfg/solve.hpp"
#include "support/test_support.hpp"

namespace mfswarm {
namespace {

constexpr double kPairDs = 2.5;        // d_s [m]
constexpr double kPhiWidth = 1.25;     // costs.collision_width [m]
const double kStd0 = std::sqrt(30.0);  // the paper's initial std [m]

// Cell averages of N(mu, sd^2) on n cells of width dx from x0.
std::vector<double> line_gaussian(int n, double dx, double x0, double mu, double sd) {
  std::vector<double> m(n);
  const double r = sd * std::sqrt(2.0);
  for (int i = 0; i < n; ++i) {
    const double lo = x0 + i * dx;
    m[i] = 0.5 * (std::erf((lo + dx - mu) / r) - std::erf((lo - mu) / r)) / dx;
  }
  return m;
}

// The isotropic Gaussian's cell averages on nx x ny cells (row-major).
std::vector<double> plane_gaussian(int nx, int ny, double dx, double dy, double x0, double y0,
                                   double mx, double my, double sd) {
  const auto gx = line_gaussian(nx, dx, x0, mx, sd), gy = line_gaussian(ny, dy, y0, my, sd);
  std::vector<double> m(static_cast<size_t>(nx) * ny);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) m[static_cast<size_t>(i) * ny + j] = gx[i] * gy[j];
  return m;
}

double observed_order(double coarse, double fine) { return std::log2(std::abs(coarse / fine)); }

// A Gaussian centred off the cells' symmetry on a window of +-11 std (line) or +-8 std (plane).
constexpr double kOffMean = 60.37;
constexpr double kLineWindow = 120.0;

// The three functionals of a test: the sharpened cubic weights (collision_fraction), the
// sharpened tent and the tent alone (the piecewise-constant density's exact functional).
enum class Functional { cubic, sharpened_tent, cells };

double line_fraction_error(double dx, Functional f) {
  const int n = static_cast<int>(std::lround(kLineWindow / dx));
  const auto m = line_gaussian(n, dx, 0.0, kOffMean, kStd0);
  const double c =
      f == Functional::cubic ? collision_fraction(m.data(), n, dx, kPairDs)
      : f == Functional::cells
          ? pair_sum(m.data(), n, collision_pair_weights(dx, kPairDs, PairSpline::tent))
          : pair_sum(m.data(), n, sharpened_pair_weights(dx, kPairDs, PairSpline::tent));
  return c / std::erf(kPairDs / (2.0 * kStd0)) - 1.0;
}

double plane_fraction_error(double dx, Functional f) {
  const double half = 8.0 * kStd0, x0 = kOffMean - half, y0 = kOffMean - 10.0 - half - 0.21;
  const int n = static_cast<int>(std::ceil(2.0 * half / dx));
  const auto m = plane_gaussian(n, n, dx, dx, x0, y0, kOffMean, kOffMean - 10.0, kStd0);
  const double c =
      f == Functional::cubic ? collision_fraction(m.data(), n, n, dx, dx, kPairDs)
      : f == Functional::cells
          ? pair_sum(m.data(), n, n, collision_pair_weights(dx, dx, kPairDs, PairSpline::tent))
          : pair_sum(m.data(), n, n, sharpened_pair_weights(dx, dx, kPairDs, PairSpline::tent));
  return c / (1.0 - std::exp(-kPairDs * kPairDs / (4.0 * kStd0 * kStd0))) - 1.0;
}

}  // namespace

TEST(MfgCollision, SharpeningIsTheSecondAndFourthDifferenceAndKeepsTheSum) {
  // 1-D: W' = W - c2 (W_(k+1) - 2 W_k + W_(k-1)), grown by one offset; the sum is unchanged.
  const std::vector<double> w = {1.0, 3.0, 5.0, 3.0, 1.0};
  const auto s = sharpen_stencil(w, 2, 0, {0.25, 0.0});
  const std::vector<double> expect = {-0.25, 0.75, 3.0, 6.0, 3.0, 0.75, -0.25};
  ASSERT_EQ(s.size(), expect.size());
  double a = 0.0, b = 0.0;
  for (size_t i = 0; i < s.size(); ++i) {
    EXPECT_NEAR(s[i], expect[i], 1e-15) << i;
    b += s[i];
  }
  for (double v : w) a += v;
  EXPECT_NEAR(a, b, 1e-14);
  // An impulse: 1 + 2 c2 + 6 c4 at the centre, -c2 - 4 c4 beside it, c4 two offsets out; in the
  // plane the product of the two axes' operators.
  const auto p = sharpen_stencil({1.0}, 0, 0, {0.1, 0.01}, {0.2, 0.0});
  ASSERT_EQ(p.size(), 15u);  // 5 x 3
  const double cx = 1.0 + 0.2 + 0.06, cy = 1.0 + 0.4;
  EXPECT_NEAR(p[2 * 3 + 1], cx * cy, 1e-15);
  EXPECT_NEAR(p[1 * 3 + 1], -0.14 * cy, 1e-15);  // offset (-1, 0)
  EXPECT_NEAR(p[0 * 3 + 1], 0.01 * cy, 1e-15);   // offset (-2, 0)
  EXPECT_NEAR(p[2 * 3 + 0], -0.2 * cx, 1e-15);   // offset (0, -1)
  EXPECT_NEAR(p[1 * 3 + 0], 0.14 * 0.2, 1e-15);  // offset (-1, -1)
  // The coefficients undo sinc^p: (1 + 4 c2 s + 16 c4 s^2) sinc^p(t) - 1 = O(t^4) with c2 only
  // and O(t^6) with c4 (s = sin^2 t).
  for (int order : {2, 4, 6}) {
    auto residual = [order](double t, bool sixth) {
      const Sharpening c = bspline_sharpening(order, sixth);
      const double sg = std::sin(t) * std::sin(t);
      return (1.0 + 4.0 * c.c2 * sg + 16.0 * c.c4 * sg * sg) * std::pow(std::sin(t) / t, order) -
             1.0;
    };
    EXPECT_NEAR(std::log2(residual(0.02, false) / residual(0.01, false)), 4.0, 0.01) << order;
    EXPECT_NEAR(std::log2(residual(0.04, true) / residual(0.02, true)), 6.0, 0.02) << order;
  }
  EXPECT_DOUBLE_EQ(bspline_sharpening(4, false).c2, 1.0 / 6.0);  // the tent's W - (1/6) delta^2 W
  EXPECT_DOUBLE_EQ(bspline_sharpening(6, true).c4, 13.0 / 240.0);
}

TEST(MfgCollision, FastSumMatchesItsTwin) {
  // The sharpened stencil sum against every pair of cells, each offset's weight by Gauss-Legendre
  // on the spline's pieces and the sharpening applied to m. The density reaches the grid's edges,
  // where the padded cells of the twin carry delta^2 m.
  for (PairSpline spline : {PairSpline::cubic, PairSpline::tent})
    for (const auto& [dx, ds, n] : {std::tuple{0.5, 2.5, 120}, std::tuple{2.0, 2.5, 40},
                                    std::tuple{0.7, 2.5, 53}, std::tuple{3.0, 2.5, 17}}) {
      std::vector<double> m(n);
      for (int i = 0; i < n; ++i) m[i] = 1.0 + 0.8 * std::sin(0.37 * i) + 0.1 * (i % 3);
      const auto w = collision_pair_weights(dx, ds, spline),
                 s = sharpened_pair_weights(dx, ds, spline);
      const double fast = pair_sum(m.data(), n, s);
      const double direct = collision_fraction_direct(m.data(), n, dx, ds, spline);
      EXPECT_NEAR(fast, direct, 1e-12 * fast) << dx;
      if (spline == PairSpline::cubic) {
        EXPECT_EQ(fast, collision_fraction(m.data(), n, dx, ds));
      }
      // Every point sees the interval of 2 d_s (the splines are partitions of unity): sum W =
      // dx 2 d_s, and the sharpening keeps that sum; W > 0 on its reach, and W' has negative
      // weights.
      double total = 0.0, sharp = 0.0;
      for (size_t k = 0; k < w.size(); ++k) total += (k ? 2.0 : 1.0) * w[k];
      for (size_t k = 0; k < s.size(); ++k) sharp += (k ? 2.0 : 1.0) * s[k];
      EXPECT_NEAR(total, 2.0 * dx * ds, 1e-12) << dx;
      EXPECT_NEAR(sharp, 2.0 * dx * ds, 1e-12) << dx;
      EXPECT_GT(*std::min_element(w.begin(), w.end()), 0.0) << dx;
      EXPECT_LT(*std::min_element(s.begin(), s.end()), 0.0) << dx;
    }
  // The tent's weights are those of the piecewise-constant density: two cells within d_s - dx of
  // each other overlap wholly (dx^2), and at 0.5 m cells with d_s = 2.5 m the 5th and 6th offsets
  // are the triangles dx^2 / 2 and 0.
  const auto t = collision_pair_weights(0.5, 2.5, PairSpline::tent);
  ASSERT_EQ(t.size(), 6u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(t[k], 0.25, 1e-15) << k;
  EXPECT_NEAR(t[5], 0.125, 1e-15);
}

TEST(MfgCollision, LineMatchesErfToSixthOrder) {
  // erf(d_s / (2 s)) for a Gaussian of std s, at the paper's 0.5 m cells and two halvings, and
  // from 0.4 m, where d_s / dx (6.25, 12.5, 25) puts the cells' edges elsewhere against d_s.
  double e[3], off[3], raw[3], tent[3];
  for (int r = 0; r < 3; ++r) {
    e[r] = line_fraction_error(0.5 / (1 << r), Functional::cubic);
    off[r] = line_fraction_error(0.4 / (1 << r), Functional::cubic);
    raw[r] = line_fraction_error(0.5 / (1 << r), Functional::cells);
    tent[r] = line_fraction_error(0.4 / (1 << r), Functional::sharpened_tent);
  }
  std::printf(
      "line c_MF error at 0.5, 0.25, 0.125 m: %.3e %.3e %.3e (orders %.2f %.2f); at 0.4, 0.2, "
      "0.1 m: %.3e %.3e %.3e (orders %.2f %.2f); piecewise-constant: %.3e %.3e %.3e (orders %.2f "
      "%.2f); sharpened tent at 0.4, 0.2, 0.1 m: %.3e %.3e %.3e (orders %.2f %.2f)\n",
      e[0], e[1], e[2], observed_order(e[0], e[1]), observed_order(e[1], e[2]), off[0], off[1],
      off[2], observed_order(off[0], off[1]), observed_order(off[1], off[2]), raw[0], raw[1],
      raw[2], observed_order(raw[0], raw[1]), observed_order(raw[1], raw[2]), tent[0], tent[1],
      tent[2], observed_order(tent[0], tent[1]), observed_order(tent[1], tent[2]));
  EXPECT_LT(std::abs(e[0]), 1e-7);
  for (int r = 0; r < 2; ++r) {
    EXPECT_NEAR(observed_order(e[r], e[r + 1]), 6.0, 0.3) << r;
    EXPECT_GT(observed_order(off[r], off[r + 1]), 5.0) << r;
    EXPECT_NEAR(observed_order(raw[r], raw[r + 1]), 2.0, 0.05) << r;
  }
  EXPECT_LT(raw[0], -5e-4);  // what the sharpening removes
  // The sharpened tent (the O(dx^4) form W - (1/6) delta^2 W) keeps a sampling term of O(dx^3)
  // that changes sign with d_s / dx: from 0.4 m it is not even monotone.
  EXPECT_LT(tent[0] * tent[1], 0.0);
  // The figure of the piecewise-constant density: z - z' gains dx^2 / 3 of variance (dx^2 / 12
  // per point from the averaging, as much again from spreading each average over its cell), so
  // its C is erf(d_s / (2 s')) with s'^2 = s^2 + dx^2 / 6.
  const double dx = 0.5;
  const double cells =
      (1.0 + line_fraction_error(dx, Functional::cells)) * std::erf(kPairDs / (2.0 * kStd0));
  EXPECT_NEAR(cells, std::erf(kPairDs / (2.0 * std::sqrt(kStd0 * kStd0 + dx * dx / 6.0))),
              1e-6 * cells);
}

TEST(MfgCollision, InitialFractionOfThePaperLineMatchesErf) {
  // configs/paper.yaml as shipped: its grid and initial density, the closed form to 0.1% (in fact
  // to 1e-7; the piecewise-constant functional was 0.067% low).
  const Scenario s = load_scenario_file((test::source_dir() / "configs/paper.yaml").string());
  const Grid g = make_grid(s);
  const auto m = initial_density(s, g);
  const double ds = s.geometry.safety_distance;
  const double c = collision_fraction(m.data(), g.space[0].size, g.dx(), ds);
  const double exact = std::erf(ds / (2.0 * s.initial.std));
  std::printf("paper line c_MF(0) %.6f, erf %.6f, relative %.2e\n", c, exact, c / exact - 1.0);
  EXPECT_NEAR(c, exact, 1e-3 * exact);
  EXPECT_NEAR(c, exact, 1e-7 * exact);
}

TEST(MfgPlaneCollision, FastSumMatchesItsTwin) {
  const int nx = 10, ny = 9;
  for (PairSpline spline : {PairSpline::cubic, PairSpline::tent})
    for (const auto& [dx, dy] : {std::pair{1.0, 1.2}, std::pair{2.0, 2.0}}) {
      std::vector<double> m(static_cast<size_t>(nx) * ny);
      for (int i = 0; i < nx * ny; ++i) m[i] = 1.0 + 0.7 * std::sin(0.31 * i) + 0.2 * (i % 4);
      // The sharpened stencil sum against all cell pairs with polar-quadrature weights and the
      // sharpening applied to m (padded grid); the polar rule's own error is about 1e-9 for the
      // cubic (C^2) and 1e-5 for the tent (C^0).
      const double fast =
          pair_sum(m.data(), nx, ny, sharpened_pair_weights(dx, dy, kPairDs, spline));
      const double direct = collision_fraction_direct(m.data(), nx, ny, dx, dy, kPairDs, spline);
      EXPECT_NEAR(fast, direct, (spline == PairSpline::cubic ? 1e-8 : 1e-5) * fast)
          << dx << " " << dy;
      if (spline == PairSpline::cubic) {
        EXPECT_EQ(fast, collision_fraction(m.data(), nx, ny, dx, dy, kPairDs));
      }
      // Every point of a cell sees the disc of radius d_s: sum W = dx dy pi d_s^2, kept by W'.
      for (const PlanePairWeights& pw : {collision_pair_weights(dx, dy, kPairDs, spline),
                                         sharpened_pair_weights(dx, dy, kPairDs, spline)}) {
        double total = 0.0;
        for (double w : pw.w) total += w;
        EXPECT_NEAR(total, dx * dy * kPi * kPairDs * kPairDs, 1e-10 * total);
      }
    }
}

TEST(MfgPlaneCollision, PlaneMatchesTheClosedFormToSixthOrder) {
  // 1 - exp(-d_s^2 / (4 s^2)) at configs/paper_plane.yaml's 1 m cells and two halvings, and at
  // the plane study's 2 m.
  double e[3], raw[3], tent[3];
  for (int r = 0; r < 3; ++r) {
    e[r] = plane_fraction_error(1.0 / (1 << r), Functional::cubic);
    raw[r] = plane_fraction_error(1.0 / (1 << r), Functional::cells);
    tent[r] = plane_fraction_error(1.0 / (1 << r), Functional::sharpened_tent);
  }
  const double e2 = plane_fraction_error(2.0, Functional::cubic),
               raw2 = plane_fraction_error(2.0, Functional::cells);
  std::printf(
      "plane c_MF error at 2, 1, 0.5, 0.25 m: %.3e %.3e %.3e %.3e (orders %.2f %.2f %.2f); "
      "piecewise-constant: %.3e %.3e %.3e %.3e (orders %.2f %.2f %.2f); sharpened tent: "
      "%.3e %.3e %.3e (orders %.2f %.2f)\n",
      e2, e[0], e[1], e[2], observed_order(e2, e[0]), observed_order(e[0], e[1]),
      observed_order(e[1], e[2]), raw2, raw[0], raw[1], raw[2], observed_order(raw2, raw[0]),
      observed_order(raw[0], raw[1]), observed_order(raw[1], raw[2]), tent[0], tent[1], tent[2],
      observed_order(tent[0], tent[1]), observed_order(tent[1], tent[2]));
  EXPECT_LT(std::abs(e[0]), 1e-5);
  EXPECT_LT(std::abs(e2), 2e-4);
  for (int r = 0; r < 2; ++r) {
    EXPECT_NEAR(observed_order(e[r], e[r + 1]), 6.0, 0.3) << r;
    EXPECT_NEAR(observed_order(raw[r], raw[r + 1]), 2.0, 0.05) << r;
  }
  EXPECT_LT(raw2, -0.02);  // the piecewise-constant functional at 2 m
  // The sharpened tent from 1 m (d_s / dx = 2.5, 5, 10): its O(dx^3.5) sampling term shows.
  EXPECT_LT(observed_order(tent[0], tent[1]), 3.0);
  // The piecewise-constant density's figure: s^2 + dx^2 / 6 per axis (at 0.5 m; the cell's higher
  // cumulants add 2e-5 at 1 m).
  const double s2 = kStd0 * kStd0 + 0.25 / 6.0;
  EXPECT_NEAR(raw[1],
              (1.0 - std::exp(-kPairDs * kPairDs / (4.0 * s2))) /
                      (1.0 - std::exp(-kPairDs * kPairDs / (4.0 * kStd0 * kStd0))) -
                  1.0,
              1e-5);
}

TEST(MfgPlaneCollision, InitialFractionOfThePaperPlaneMatchesTheClosedForm) {
  // configs/paper_plane.yaml as shipped (1 m cells) and the plane study's 2 m cells.
  for (const char* dx : {"mfg.dx=1", "mfg.dx=2"}) {
    const Scenario s =
        load_scenario_file((test::source_dir() / "configs/paper_plane.yaml").string(), {dx});
    const Grid g = make_grid(s);
    const auto m = initial_density(s, g);
    const double ds = s.geometry.safety_distance, sd = s.initial.std;
    const double c =
        collision_fraction(m.data(), g.space[0].size, g.space[1].size, g.dx(), g.space[1].step, ds);
    const double exact = 1.0 - std::exp(-ds * ds / (4.0 * sd * sd));
    std::printf("paper plane (%s) c_MF(0) %.6f, closed form %.6f, relative %.2e\n", dx, c, exact,
                c / exact - 1.0);
    EXPECT_NEAR(c, exact, 1e-3 * exact) << dx;
    EXPECT_NEAR(c, exact, 2e-4 * exact) << dx;
  }
}

namespace {

// The node value of the coupling, int N(y; mu, s^2) phi(x - y) dy = w / sqrt(w^2 + s^2) exp(...)
// per axis, and the pair functional int int m m phi = (w^2 / (w^2 + 2 s^2))^(dims / 2).
double node_gauss(double x, double mu) {
  const double v = kPhiWidth * kPhiWidth + kStd0 * kStd0;
  return kPhiWidth / std::sqrt(v) * std::exp(-(x - mu) * (x - mu) / (2.0 * v));
}
double pair_gauss(int dims) {
  return std::pow(kPhiWidth * kPhiWidth / (kPhiWidth * kPhiWidth + 2.0 * kStd0 * kStd0),
                  0.5 * dims);
}

struct CouplingError {
  double node = 0.0;  // max_i |S_i - S(z_i)| / max S [-]
  double pair = 0.0;  // relative error of int int m m phi [-]
};

// S = K' * m by the solver's FFT convolution, for the line (dims 1) or the plane, against the
// closed forms. The pair functional pairs the cell averages with the node values to O(dx^4):
// int m S = sum dx^dims m_i (S_i - (1/24) sum_axes delta^2 S_i) (a cell average is the density
// convolved with its cell, variance dx^2 / 12 per axis).
CouplingError coupling_error(int dims, double dx, bool sharpened) {
  const double half = 8.0 * kStd0, mx = kOffMean, my = kOffMean - 10.0;
  const double x0 = mx - half - 0.13, y0 = my - half + 0.29;
  const int nx = static_cast<int>(std::ceil(2.0 * half / dx)), ny = dims == 2 ? nx : 1;
  const auto m = dims == 1 ? line_gaussian(nx, dx, x0, mx, kStd0)
                           : plane_gaussian(nx, ny, dx, dx, x0, y0, mx, my, kStd0);
  const auto w = dims == 1 ? (sharpened ? collision_kernel_weights(nx, dx, kPhiWidth)
                                        : gaussian_weights(nx, dx, kPhiWidth))
                           : (sharpened ? collision_kernel_weights(nx, ny, dx, dx, kPhiWidth)
                                        : gaussian_weights(nx, ny, dx, dx, kPhiWidth));
  FftConvolution conv(nx, ny);
  const int id = conv.add_kernel(w);
  std::vector<double> S(m.size());
  conv.apply(id, m.data(), S.data());
  CouplingError out;
  double top = 0.0, pair = 0.0;
  auto at = [&](int i, int j) {
    return i >= 0 && i < nx && j >= 0 && j < ny ? S[static_cast<size_t>(i) * ny + j] : 0.0;
  };
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const double x = x0 + (i + 0.5) * dx, y = y0 + (j + 0.5) * dx;
      const double exact = node_gauss(x, mx) * (dims == 2 ? node_gauss(y, my) : 1.0);
      const double si = at(i, j);
      top = std::max(top, exact);
      out.node = std::max(out.node, std::abs(si - exact));
      double lap = at(i + 1, j) - 2.0 * si + at(i - 1, j);
      if (dims == 2) lap += at(i, j + 1) - 2.0 * si + at(i, j - 1);
      pair += std::pow(dx, dims) * m[static_cast<size_t>(i) * ny + j] * (si - lap / 24.0);
    }
  out.node /= top;
  out.pair = pair / pair_gauss(dims) - 1.0;
  return out;
}

}  // namespace

TEST(MfgCollisionCoupling, NodeValuesAndPairFunctionalToFourthOrder) {
  // Line at the paper's 0.5 m cells and halves; the plane at configs/paper_plane.yaml's 1 m.
  for (const auto& [dims, dx] : {std::pair{1, 0.5}, std::pair{2, 1.0}}) {
    CouplingError e[3], raw[3];
    for (int r = 0; r < 3; ++r) {
      e[r] = coupling_error(dims, dx / (1 << r), true);
      raw[r] = coupling_error(dims, dx / (1 << r), false);
    }
    std::printf(
        "coupling, %dD at %g, %g, %g m: node %.3e %.3e %.3e (orders %.2f %.2f), pair "
        "%.3e %.3e %.3e (orders %.2f %.2f); cell integrals only: node %.3e %.3e (order "
        "%.2f)\n",
        dims, dx, dx / 2, dx / 4, e[0].node, e[1].node, e[2].node,
        observed_order(e[0].node, e[1].node), observed_order(e[1].node, e[2].node), e[0].pair,
        e[1].pair, e[2].pair, observed_order(e[0].pair, e[1].pair),
        observed_order(e[1].pair, e[2].pair), raw[0].node, raw[1].node,
        observed_order(raw[0].node, raw[1].node));
    for (int r = 0; r < 2; ++r) {
      EXPECT_NEAR(observed_order(e[r].node, e[r + 1].node), 4.0, 0.3) << dims << " " << r;
      EXPECT_NEAR(observed_order(e[r].pair, e[r + 1].pair), 4.0, 0.3) << dims << " " << r;
    }
    EXPECT_NEAR(observed_order(raw[0].node, raw[1].node), 2.0, 0.1) << dims;
    EXPECT_LT(e[0].node, 0.05 * raw[0].node) << dims;
    EXPECT_LT(std::abs(e[0].pair), dims == 1 ? 1e-5 : 1e-4) << dims;
  }
}

TEST(MfgCollisionCoupling, SharpenedKernelMatchesItsTwin) {
  // The FFT with K' against the direct sum of the cell integrals K over the grid padded by one
  // cell, with (I - delta_x^2 / 12)(I - delta_y^2 / 12) m there (delta^2 K * m = K * delta^2 m).
  for (const auto& grid :
       {std::tuple{31, 1, 0.5, 0.5}, std::tuple{9, 12, 1.0, 0.8}, std::tuple{14, 7, 2.0, 2.0}}) {
    // Plain variables, not structured bindings: clang 14 cannot capture those in a lambda.
    const int nx = std::get<0>(grid), ny = std::get<1>(grid);
    const double dx = std::get<2>(grid), dy = std::get<3>(grid);
    const int n = nx * ny;
    std::vector<double> m(n);
    for (int i = 0; i < n; ++i) m[i] = 1.0 + 0.6 * std::sin(0.41 * i) + 0.3 * std::cos(1.3 * i);
    const auto w = ny == 1 ? collision_kernel_weights(nx, dx, kPhiWidth)
                           : collision_kernel_weights(nx, ny, dx, dy, kPhiWidth);
    FftConvolution conv(nx, ny);
    const int id = conv.add_kernel(w);
    std::vector<double> fast(n);
    conv.apply(id, m.data(), fast.data());
    // K on offsets up to (nx, ny): the padded cells are one beyond the grid.
    const int px = nx + 1, py = ny == 1 ? 1 : ny + 1;
    const auto k =
        ny == 1 ? gaussian_weights(px, dx, kPhiWidth) : gaussian_weights(px, py, dx, dy, kPhiWidth);
    const int ky = 2 * py - 1;
    auto mat = [&](int i, int j) {
      return i >= 0 && i < nx && j >= 0 && j < ny ? m[static_cast<size_t>(i) * ny + j] : 0.0;
    };
    auto dxx = [&](int a, int b) { return mat(a + 1, b) - 2.0 * mat(a, b) + mat(a - 1, b); };
    const int jlo = ny == 1 ? 0 : -1, jhi = ny == 1 ? 0 : ny;
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) {
        double sum = 0.0;
        for (int a = -1; a <= nx; ++a)
          for (int b = jlo; b <= jhi; ++b) {
            double v = mat(a, b) - dxx(a, b) / 12.0;
            if (ny > 1)
              v -= (mat(a, b + 1) - 2.0 * mat(a, b) + mat(a, b - 1)) / 12.0 -
                   (dxx(a, b + 1) - 2.0 * dxx(a, b) + dxx(a, b - 1)) / 144.0;
            sum += k[static_cast<size_t>(i - a + px - 1) * ky + (j - b + py - 1)] * v;
          }
        ASSERT_NEAR(fast[static_cast<size_t>(i) * ny + j], sum, 1e-13 * std::abs(sum) + 1e-15)
            << nx << " " << ny << " " << i << " " << j;
      }
  }
}

TEST(MfgCollisionCoupling, SharpenedKernelStaysPositiveSemidefinite) {
  // The game's monotonicity (Lasry-Lions) needs sum (m1 - m2) K' (m1 - m2) >= 0 for every pair of
  // densities: K' positive semidefinite. The sharpening multiplies the symbol by
  // 1 + (1/3) sum_axes sin^2 >= 1, so K' is PSD where K is, although its outer weights go negative.
  for (double dx : {0.25, 0.5, 1.0, 2.0, 3.0, 6.0}) {
    const int n = 60;
    const auto w = collision_kernel_weights(n, dx, kPhiWidth);
    double lo = 0.0, top = 0.0;
    for (double v : w) {
      lo = std::min(lo, v);
      top = std::max(top, v);
    }
    Eigen::MatrixXd a(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) a(i, j) = w[static_cast<size_t>(i - j + n - 1)];
    const double least = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues().minCoeff();
    std::printf("dx %.2f: most negative weight %.2e of the peak, least eigenvalue %.2e of it\n", dx,
                lo / top, least / top);
    EXPECT_GE(least, -1e-12 * top) << dx;
    // The negative weights: -1/12 of a cell's own beside it once phi is narrower than a cell.
    EXPECT_GT(lo, (dx <= 2.0 ? -0.015 : -0.07) * top) << dx;
  }
  // The plane's kernel at the plane study's 2 m and the shipped 1 m: the symbol on a grid of
  // frequencies (the quadratic form of every plane wave), at least 0.
  for (double dx : {1.0, 2.0}) {
    const int n = 24, wy = 2 * n - 1;
    const auto w = collision_kernel_weights(n, n, dx, dx, kPhiWidth);
    double least = 1e300, top = 0.0;
    for (int p = 0; p <= 32; ++p)
      for (int q = 0; q <= 32; ++q) {
        const double u = kPi * p / 32, v = kPi * q / 32;
        double sym = 0.0;
        for (int k = -(n - 1); k <= n - 1; ++k)
          for (int l = -(n - 1); l <= n - 1; ++l)
            sym += w[static_cast<size_t>(k + n - 1) * wy + (l + n - 1)] * std::cos(k * u + l * v);
        least = std::min(least, sym);
        top = std::max(top, sym);
      }
    std::printf("plane dx %.1f: least symbol %.2e of the largest\n", dx, least / top);
    EXPECT_GT(least, 0.0) << dx;
  }
}

}  // namespace mfswarm
