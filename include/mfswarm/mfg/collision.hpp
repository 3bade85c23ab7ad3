#pragma once
// The mean-field collision fraction C = int int m(x) m(y) 1(|x - y| < d_s) dx dy [-] on the line,
// exact for a piecewise-constant (cell-average) density. For a Gaussian of std s it equals
// erf(d_s / (2 s)), because x - y ~ N(0, 2 s^2).
#include <vector>

namespace mfswarm {

// Pair weights W_k = int_cell_i int_cell_j 1(|x - y| < d_s) dx dy for cells k = i - j apart,
// k = 0 .. kmax (the list ends where W vanishes) [m^2].
std::vector<double> collision_pair_weights(double dx, double safety_distance);

// C for cell averages m (n) [1/m] of width dx [m]. O(n d_s / dx).
double collision_fraction(const double* m, int n, double dx, double safety_distance);

// The same by the O(n^2) double sum with an explicit overlap integral per pair (test twin).
double collision_fraction_direct(const double* m, int n, double dx, double safety_distance);

// The plane: C = int int m(z) m(z') 1(|z - z'| < d_s) for cell averages m (nx x ny, row-major,
// [1/m^2]) on dx x dy cells. For an isotropic Gaussian of std s per axis it equals
// 1 - exp(-d_s^2 / (4 s^2)), because |z - z'|^2 / (2 s^2) is chi-square with 2 degrees of freedom.
struct PlanePairWeights {
  int kx = 0, ky = 0;     // offsets -kx .. kx, -ky .. ky carry weight
  std::vector<double> w;  // (2 kx + 1) x (2 ky + 1), offset (k, l) at (k + kx)(2 ky + 1) + l + ky
                          // [m^4]
};
PlanePairWeights collision_pair_weights(double dx, double dy, double safety_distance);
double collision_fraction(const double* m, int nx, int ny, double dx, double dy,
                          double safety_distance);
// The plane's twin: the midpoint rule on a q x q sub-grid of every cell, all sub-point pairs.
double collision_fraction_direct(const double* m, int nx, int ny, double dx, double dy,
                                 double safety_distance, int q);

}  // namespace mfswarm
