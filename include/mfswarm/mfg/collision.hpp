#pragma once
// The mean-field collision fraction C = int int m(z) m(z') 1(|z - z'| < d_s) [-] from cell averages
// m, on the line and in the plane. For a Gaussian of std s (per axis) it equals erf(d_s / (2 s))
// on the line and 1 - exp(-d_s^2 / (4 s^2)) in the plane, because z - z' ~ N(0, 2 s^2) per axis.
//
// C = sum_ij m_i m_j W'_(i-j): pair weights W, the indicator smoothed by a B-spline of the cells
// and sampled at the cell offsets, sharpened by W' = S_x S_y W (mfg/sharpen.hpp). Two splines
// (docs/model.md section 10):
// - `tent` (degree 1): W are the exact pair weights of the piecewise-constant density, the cell
//   averages spread over their cells. Alone they give that density's C, in which z - z' has
//   dx^2 / 3 more variance per axis than for the smooth density (dx^2 / 12 per point from the
//   averaging, as much again from the spreading): C reads low by O(dx^2), 2.1% for the paper
//   plane's initial Gaussian at dx = 2 m. W - (1/6) delta^2 W removes that, but W is only C^1 in
//   the offset and sampling it leaves a term of O(dx^3) on the line (about O(dx^3.5) in the
//   plane) whose sign changes with d_s / dx.
// - `cubic` (degree 3, what collision_fraction uses): W is C^3 in the offset, and the sharpening
//   S = I - (1/4) delta^2 + (13/240) delta^4 per axis removes the smoothing to O(dx^6): the error
//   falls at sixth order, -1e-8 of C on the paper line's 0.5 m cells, -1.4e-6 and -8e-5 in the
//   plane at 1 m and 2 m.
#include <vector>

namespace mfswarm {

enum class PairSpline { tent, cubic };

// Pair weights W_k, k = 0 .. kmax (the last one with W_k > 0) [m^2], and W' on k = 0 .. kmax + r
// (r = 1 for the tent, 2 for the cubic; some outer weights are small and negative).
std::vector<double> collision_pair_weights(double dx, double safety_distance,
                                           PairSpline spline = PairSpline::cubic);
std::vector<double> sharpened_pair_weights(double dx, double safety_distance,
                                           PairSpline spline = PairSpline::cubic);
// sum_i sum_j m_i m_j w_|i - j| for the half stencil w (k = 0 .. w.size() - 1). O(n w.size()).
double pair_sum(const double* m, int n, const std::vector<double>& w);

// C for cell averages m (n) [1/m] of width dx [m]: pair_sum with the sharpened cubic weights.
// O(n (d_s / dx + 4)).
double collision_fraction(const double* m, int n, double dx, double safety_distance);

// The twin of pair_sum with the sharpened weights of `spline`, O(n^2): every pair of cells, the
// weight of each offset by Gauss-Legendre on the spline's polynomial pieces (exact, independent
// of the closed-form primitives), and the sharpening applied to m instead of W (sum m m delta^2 W
// = sum (delta^2 m) m W with m = 0 outside the grid).
double collision_fraction_direct(const double* m, int n, double dx, double safety_distance,
                                 PairSpline spline = PairSpline::cubic);

// The plane: C for cell averages m (nx x ny, row-major, [1/m^2]) on dx x dy cells.
struct PlanePairWeights {
  int kx = 0, ky = 0;     // offsets -kx .. kx, -ky .. ky carry weight
  std::vector<double> w;  // (2 kx + 1) x (2 ky + 1), offset (k, l) at (k + kx)(2 ky + 1) + l + ky
                          // [m^4]
};
PlanePairWeights collision_pair_weights(double dx, double dy, double safety_distance,
                                        PairSpline spline = PairSpline::cubic);
// W' = S_x S_y W on the stencil r offsets wider.
PlanePairWeights sharpened_pair_weights(double dx, double dy, double safety_distance,
                                        PairSpline spline = PairSpline::cubic);
double pair_sum(const double* m, int nx, int ny, const PlanePairWeights& pw);
double collision_fraction(const double* m, int nx, int ny, double dx, double dy,
                          double safety_distance);
// The plane's twin: every pair of cells, each offset's weight by composite Gauss-Legendre in polar
// coordinates over the disc (independent of the fast path's integration order and primitives; to
// about 1e-9 for `cubic`, 1e-5 for `tent`), the sharpening applied to m on the padded grid.
// O((nx ny)^2).
double collision_fraction_direct(const double* m, int nx, int ny, double dx, double dy,
                                 double safety_distance, PairSpline spline = PairSpline::cubic);

}  // namespace mfswarm
