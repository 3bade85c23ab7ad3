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

}  // namespace mfswarm
