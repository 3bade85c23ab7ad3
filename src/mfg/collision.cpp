#include "mfswarm/mfg/collision.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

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
  // the two axes. For fixed s the u-integral is exact (the indicator is an interval of u). The
  // s-integrand vanishes outside |k dx + s| < ds and behaves as a square root at those ends; it is
  // split there and at the tent's kink s = 0, and an end where it has its square root is removed
  // by s = end -/+ t^2; each piece then takes composite 5-point Gauss-Legendre (smooth integrand).
  static const double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                               0.9061798459386640};
  static const double wg[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                               0.4786286704993665, 0.2369268850561891};
  PlanePairWeights out;
  out.kx = static_cast<int>(std::ceil(ds / dx)) + 1;
  out.ky = static_cast<int>(std::ceil(ds / dy)) + 1;
  const int wy = 2 * out.ky + 1;
  out.w.assign(static_cast<size_t>(2 * out.kx + 1) * wy, 0.0);
  constexpr int pieces = 32;
  for (int k = 0; k <= out.kx; ++k)
    for (int l = 0; l <= out.ky; ++l) {
      auto g = [&](double s) {
        const double x = k * dx + s, r2 = ds * ds - x * x;
        if (r2 <= 0.0) return 0.0;
        const double r = std::sqrt(r2);
        return (dx - std::abs(s)) *
               (tent_primitive(r - l * dy, dy) - tent_primitive(-r - l * dy, dy));
      };
      const double lo = std::max(-dx, -ds - k * dx), hi = std::min(dx, ds - k * dx);
      if (!(hi > lo)) continue;
      std::vector<double> cuts = {lo};
      if (lo < 0.0 && hi > 0.0) cuts.push_back(0.0);
      cuts.push_back(hi);
      double sum = 0.0;
      for (size_t c = 0; c + 1 < cuts.size(); ++c) {
        const double a = cuts[c], b = cuts[c + 1];
        const bool root_a = a == -ds - k * dx, root_b = b == ds - k * dx;
        // Halves, each with at most one square-root end at its outer side.
        const double mid = 0.5 * (a + b);
        const double ends[2][2] = {{a, mid}, {mid, b}};
        for (int h = 0; h < 2; ++h) {
          const double p = ends[h][0], q = ends[h][1];
          const bool root = h == 0 ? root_a : root_b;
          const double len = root ? std::sqrt(q - p) : q - p;
          const double step = len / pieces;
          for (int piece = 0; piece < pieces; ++piece)
            for (int j = 0; j < 5; ++j) {
              const double t = step * (piece + 0.5 * (1.0 + xg[j]));
              const double w = 0.5 * step * wg[j];
              if (!root)
                sum += w * g(p + t);
              else if (h == 0)
                sum += w * 2.0 * t * g(p + t * t);  // s = a + t^2
              else
                sum += w * 2.0 * t * g(q - t * t);  // s = b - t^2
            }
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
