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

PlanePairWeights collision_pair_weights(double dx, double dy, double ds) {
  // W(k, l) = int int T_x(s) T_y(u) 1((k dx + s)^2 + (l dy + u)^2 < ds^2) ds du with the tents of
  // the two axes. For fixed s the u-integral is exact (the indicator is an interval of u); the
  // s-integral is composite 5-point Gauss-Legendre on 256 pieces per side of the tent's kink,
  // enough for its square-root ends (relative error below 1e-6 of the largest weight).
  static const double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                               0.9061798459386640};
  static const double wg[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                               0.4786286704993665, 0.2369268850561891};
  PlanePairWeights out;
  out.kx = static_cast<int>(std::ceil(ds / dx)) + 1;
  out.ky = static_cast<int>(std::ceil(ds / dy)) + 1;
  const int wy = 2 * out.ky + 1;
  out.w.assign(static_cast<size_t>(2 * out.kx + 1) * wy, 0.0);
  constexpr int pieces = 256;
  for (int k = 0; k <= out.kx; ++k)
    for (int l = 0; l <= out.ky; ++l) {
      double sum = 0.0;
      for (int side = -1; side <= 1; side += 2)  // s in [-dx, 0] and [0, dx]
        for (int piece = 0; piece < pieces; ++piece) {
          const double a = side < 0 ? -dx + dx * piece / pieces : dx * piece / pieces;
          const double h = dx / pieces;
          for (int q = 0; q < 5; ++q) {
            const double s = a + 0.5 * h * (1.0 + xg[q]);
            const double x = k * dx + s, r2 = ds * ds - x * x;
            if (r2 <= 0.0) continue;
            const double r = std::sqrt(r2);
            const double inner = tent_primitive(r - l * dy, dy) - tent_primitive(-r - l * dy, dy);
            sum += 0.5 * h * wg[q] * (dx - std::abs(s)) * inner;
          }
        }
      for (int sx : {-1, 1})
        for (int sy : {-1, 1})
          out.w[static_cast<size_t>(out.kx + sx * k) * wy + (out.ky + sy * l)] = sum;
    }
  return out;
}

double collision_fraction(const double* m, int nx, int ny, double dx, double dy, double ds) {
  const PlanePairWeights pw = collision_pair_weights(dx, dy, ds);
  const int wy = 2 * pw.ky + 1;
  double sum = 0.0;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const double mi = m[static_cast<size_t>(i) * ny + j];
      if (mi == 0.0) continue;
      double inner = 0.0;
      for (int a = std::max(0, i - pw.kx); a <= std::min(nx - 1, i + pw.kx); ++a)
        for (int b = std::max(0, j - pw.ky); b <= std::min(ny - 1, j + pw.ky); ++b)
          inner += pw.w[static_cast<size_t>(a - i + pw.kx) * wy + (b - j + pw.ky)] *
                   m[static_cast<size_t>(a) * ny + b];
      sum += mi * inner;
    }
  return sum;
}

double collision_fraction_direct(const double* m, int nx, int ny, double dx, double dy, double ds,
                                 int q) {
  // Independent of the tents: every pair of sub-cell midpoints, weight (dx dy / q^2)^2.
  const double hx = dx / q, hy = dy / q, w = hx * hy * hx * hy;
  double sum = 0.0;
  for (int i = 0; i < nx * ny; ++i)
    for (int j = 0; j < nx * ny; ++j) {
      const int di = i / ny - j / ny, dj = i % ny - j % ny;
      if (std::abs(di) * dx > ds + dx || std::abs(dj) * dy > ds + dy) continue;
      if (m[i] == 0.0 || m[j] == 0.0) continue;
      long inside = 0;
      for (int a = 0; a < q; ++a)
        for (int b = 0; b < q; ++b)
          for (int c = 0; c < q; ++c)
            for (int d = 0; d < q; ++d) {
              const double x = di * dx + (a - c) * hx, y = dj * dy + (b - d) * hy;
              inside += x * x + y * y < ds * ds ? 1 : 0;
            }
      sum += m[i] * m[j] * inside * w;
    }
  return sum;
}

}  // namespace mfswarm
