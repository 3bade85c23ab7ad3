#include "mfswarm/mfg/collision.hpp"

#include <algorithm>
#include <cmath>

namespace mfswarm {
namespace {

// For two unit-width cells a distance k dx apart, the offset s = x - y has the tent density
// T(s) = max(0, dx - |s - k dx|) over dx^2 of area. g(u) = int_-inf^u max(0, dx - |s|) ds.
double tent_primitive(double u, double dx) {
  if (u <= -dx) return 0.0;
  if (u <= 0.0) return 0.5 * (u + dx) * (u + dx);
  if (u <= dx) return dx * dx - 0.5 * (dx - u) * (dx - u);
  return dx * dx;
}

double pair_weight(int k, double dx, double ds) {
  // int 1(|k dx + s| < ds) T(s) ds = g(ds - k dx) - g(-ds - k dx)
  return tent_primitive(ds - k * dx, dx) - tent_primitive(-ds - k * dx, dx);
}

}  // namespace

std::vector<double> collision_pair_weights(double dx, double ds) {
  std::vector<double> w;
  for (int k = 0;; ++k) {
    const double v = pair_weight(k, dx, ds);
    if (v <= 0.0 && k * dx > ds + dx) break;
    w.push_back(std::max(v, 0.0));
  }
  return w;
}

double collision_fraction(const double* m, int n, double dx, double ds) {
  const std::vector<double> w = collision_pair_weights(dx, ds);
  const int kmax = static_cast<int>(w.size()) - 1;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    double inner = w[0] * m[i];
    for (int k = 1; k <= kmax; ++k) {
      if (i - k >= 0) inner += w[k] * m[i - k];
      if (i + k < n) inner += w[k] * m[i + k];
    }
    sum += m[i] * inner;
  }
  return sum;
}

double collision_fraction_direct(const double* m, int n, double dx, double ds) {
  // Midpoint rule on a q x q sub-grid of every cell pair (independent of the tent primitive).
  constexpr int q = 64;
  const double h = dx / q;
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (std::abs(i - j) * dx > ds + dx) continue;  // no point pair is closer than d_s
      int inside = 0;
      for (int a = 0; a < q; ++a)
        for (int b = 0; b < q; ++b) inside += std::abs((i - j) * dx + (a - b) * h) < ds ? 1 : 0;
      sum += m[i] * m[j] * inside * h * h;
    }
  return sum;
}

}  // namespace mfswarm
