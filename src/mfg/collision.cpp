#include "mfswarm/mfg/collision.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "mfswarm/core/units.hpp"
#include "mfswarm/mfg/sharpen.hpp"

namespace mfswarm {
namespace {

constexpr double kGaussX[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                               0.9061798459386640};
constexpr double kGaussW[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                               0.4786286704993665, 0.2369268850561891};

// The centred B-spline of unit cells, M(t) (area 1, support |t| < half), and its primitive P.
int half_support(PairSpline s) { return s == PairSpline::tent ? 1 : 2; }

double spline(double t, PairSpline s) {
  const double a = std::abs(t);
  if (s == PairSpline::tent) return std::max(0.0, 1.0 - a);
  if (a >= 2.0) return 0.0;
  if (a >= 1.0) return (2.0 - a) * (2.0 - a) * (2.0 - a) / 6.0;
  return (4.0 - 6.0 * a * a + 3.0 * a * a * a) / 6.0;
}

double spline_primitive(double t, PairSpline s) {
  if (t > 0.0) return 1.0 - spline_primitive(-t, s);
  if (s == PairSpline::tent) return t <= -1.0 ? 0.0 : 0.5 * (1.0 + t) * (1.0 + t);
  if (t <= -2.0) return 0.0;
  if (t <= -1.0) return (2.0 + t) * (2.0 + t) * (2.0 + t) * (2.0 + t) / 24.0;
  return 1.0 / 24.0 + (4.0 * t - 2.0 * t * t * t - 0.75 * t * t * t * t + 2.75) / 6.0;
}

// The sharpening per axis. The pairs of cell averages sum m_i m_(i+k) sample the density's
// autocorrelation convolved with the cells' tent (a B-spline of order 2), and the weights' spline
// adds its order: 4 for the tent, 6 for the cubic (mfg/sharpen.hpp). The tent takes the O(dx^4)
// form W - (1/6) delta^2 W (its sampling error is O(dx^3) anyway), the cubic the O(dx^6) one.
Sharpening sharpening(PairSpline s) {
  return s == PairSpline::tent ? bspline_sharpening(4, false) : bspline_sharpening(6, true);
}

// (S m)_i for i = -r .. n - 1 + r (r the sharpening's reach, m = 0 outside 0 .. n - 1): the
// sharpening applied to a line of values instead of to the weights.
std::vector<double> sharpened_line(const double* m, int n, int stride, Sharpening c) {
  const int r = sharpening_reach(c);
  auto at = [&](int i) { return i >= 0 && i < n ? m[static_cast<size_t>(i) * stride] : 0.0; };
  std::vector<double> out(n + 2 * r);
  for (int i = -r; i < n + r; ++i) {
    const double d2 = at(i + 1) - 2.0 * at(i) + at(i - 1);
    const double d4 = at(i + 2) - 4.0 * at(i + 1) + 6.0 * at(i) - 4.0 * at(i - 1) + at(i - 2);
    out[i + r] = at(i) - c.c2 * d2 + c.c4 * d4;
  }
  return out;
}

// The last offset k with W_k > 0: (k - half) dx < d_s.
int reach(double dx, double ds, PairSpline s) {
  return static_cast<int>(std::ceil(ds / dx + half_support(s))) - 1;
}

// The half stencil w (k = 0 .. h) as a centred full one.
std::vector<double> mirrored(const std::vector<double>& w) {
  const int h = static_cast<int>(w.size()) - 1;
  std::vector<double> full(2 * h + 1);
  for (int k = 0; k <= h; ++k) full[h + k] = full[h - k] = w[k];
  return full;
}

}  // namespace

std::vector<double> collision_pair_weights(double dx, double ds, PairSpline s) {
  // W_k = int dx M(t / dx) 1(|k dx + t| < d_s) dt = dx^2 (P(d_s / dx - k) - P(-d_s / dx - k))
  // [m^2]; for the tent that is int_cell_i int_cell_j 1(|x - y| < d_s) dx dy.
  std::vector<double> w;
  for (int k = 0; k <= reach(dx, ds, s); ++k)
    w.push_back(dx * dx * (spline_primitive(ds / dx - k, s) - spline_primitive(-ds / dx - k, s)));
  return w;
}

std::vector<double> sharpened_pair_weights(double dx, double ds, PairSpline s) {
  const std::vector<double> w = collision_pair_weights(dx, ds, s);
  const int h = static_cast<int>(w.size()) - 1;
  const Sharpening c = sharpening(s);
  const std::vector<double> sharp = sharpen_stencil(mirrored(w), h, 0, c);
  return {sharp.begin() + (h + sharpening_reach(c)), sharp.end()};  // offsets 0 .. h + reach
}

double pair_sum(const double* m, int n, const std::vector<double>& w) {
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

double collision_fraction(const double* m, int n, double dx, double ds) {
  return pair_sum(m, n, sharpened_pair_weights(dx, ds));
}

double collision_fraction_direct(const double* m, int n, double dx, double ds, PairSpline s) {
  // weight(k) = dx^2 int M(t) over |k + t| < d_s / dx, piece by piece between the spline's knots
  // (integers) and the interval's ends; 5-point Gauss-Legendre is exact on each cubic piece.
  const double d = ds / dx;
  auto weight = [&](int k) {
    const double lo = std::max<double>(-half_support(s), -d - k);
    const double hi = std::min<double>(half_support(s), d - k);
    double sum = 0.0;
    for (double a = lo; a < hi;) {
      const double b = std::min(hi, std::floor(a) + 1.0);
      for (int q = 0; q < 5; ++q)
        sum += 0.5 * (b - a) * kGaussW[q] * spline(0.5 * (a + b) + 0.5 * (b - a) * kGaussX[q], s);
      a = b;
    }
    return dx * dx * sum;
  };
  const Sharpening c = sharpening(s);
  const int r = sharpening_reach(c), kmax = reach(dx, ds, s);
  const std::vector<double> a = sharpened_line(m, n, 1, c);
  double sum = 0.0;
  for (int i = -r; i < n + r; ++i)
    for (int j = 0; j < n; ++j)
      if (std::abs(j - i) <= kmax) sum += a[i + r] * m[j] * weight(j - i);
  return sum;
}

PlanePairWeights collision_pair_weights(double dx, double dy, double ds, PairSpline spl) {
  // W(k, l) = int int M_x(s) M_y(u) 1((k dx + s)^2 + (l dy + u)^2 < ds^2) ds du with the splines
  // M_x(s) = dx M(s / dx) of the two axes. For fixed s the u-integral is exact (the indicator is
  // an interval of u). The s-integrand vanishes outside |k dx + s| < ds and behaves as a square
  // root at those ends; it is split there and at the spline's knots, and an end where it has its
  // square root is removed by s = end -/+ t^2; each piece then takes composite 5-point
  // Gauss-Legendre (smooth integrand).
  const int half = half_support(spl);
  PlanePairWeights out;
  out.kx = reach(dx, ds, spl);
  out.ky = reach(dy, ds, spl);
  const int wy = 2 * out.ky + 1;
  out.w.assign(static_cast<size_t>(2 * out.kx + 1) * wy, 0.0);
  constexpr int pieces = 32;
  for (int k = 0; k <= out.kx; ++k)
    for (int l = 0; l <= out.ky; ++l) {
      auto g = [&](double s) {
        const double x = k * dx + s, r2 = ds * ds - x * x;
        if (r2 <= 0.0) return 0.0;
        const double r = std::sqrt(r2);
        return dx * spline(s / dx, spl) * dy * dy *
               (spline_primitive((r - l * dy) / dy, spl) -
                spline_primitive((-r - l * dy) / dy, spl));
      };
      const double lo = std::max(-half * dx, -ds - k * dx), hi = std::min(half * dx, ds - k * dx);
      if (!(hi > lo)) continue;
      std::vector<double> cuts = {lo};
      for (int j = -half + 1; j < half; ++j)
        if (j * dx > lo && j * dx < hi) cuts.push_back(j * dx);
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
              const double t = step * (piece + 0.5 * (1.0 + kGaussX[j]));
              const double w = 0.5 * step * kGaussW[j];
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

PlanePairWeights sharpened_pair_weights(double dx, double dy, double ds, PairSpline s) {
  const PlanePairWeights pw = collision_pair_weights(dx, dy, ds, s);
  const Sharpening c = sharpening(s);
  PlanePairWeights out;
  out.kx = pw.kx + sharpening_reach(c);
  out.ky = pw.ky + sharpening_reach(c);
  out.w = sharpen_stencil(pw.w, pw.kx, pw.ky, c, c);
  return out;
}

double pair_sum(const double* m, int nx, int ny, const PlanePairWeights& pw) {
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

double collision_fraction(const double* m, int nx, int ny, double dx, double dy, double ds) {
  return pair_sum(m, nx, ny, sharpened_pair_weights(dx, dy, ds));
}

double collision_fraction_direct(const double* m, int nx, int ny, double dx, double dy, double ds,
                                 PairSpline s) {
  // W(k, l) = int_0^ds r dr int_0^2pi dx M(r cos(th) / dx - k) dy M(r sin(th) / dy - l) dth on a
  // 256 x 512 composite 5-point grid of the disc; one quadrant of offsets, mirrored (M is even).
  const int kx = reach(dx, ds, s), ky = reach(dy, ds, s), wy = 2 * ky + 1;
  constexpr int nr = 256, nth = 512;
  std::vector<double> cx(5 * nth), sy(5 * nth), wth(5 * nth);
  for (int b = 0; b < nth; ++b)
    for (int q = 0; q < 5; ++q) {
      const double th = 2.0 * kPi * (b + 0.5 * (1.0 + kGaussX[q])) / nth;
      cx[5 * b + q] = std::cos(th) / dx;
      sy[5 * b + q] = std::sin(th) / dy;
      wth[5 * b + q] = kPi / nth * kGaussW[q];
    }
  std::vector<double> w(static_cast<size_t>(2 * kx + 1) * wy, 0.0);
  for (int k = 0; k <= kx; ++k)
    for (int l = 0; l <= ky; ++l) {
      double sum = 0.0;
      for (int a = 0; a < nr; ++a)
        for (int p = 0; p < 5; ++p) {
          const double r = ds * (a + 0.5 * (1.0 + kGaussX[p])) / nr;
          double ring = 0.0;
          for (int t = 0; t < 5 * nth; ++t)
            ring += wth[t] * spline(r * cx[t] - k, s) * spline(r * sy[t] - l, s);
          sum += 0.5 * ds / nr * kGaussW[p] * r * ring;
        }
      for (int sx : {-1, 1})
        for (int sl : {-1, 1})
          w[static_cast<size_t>(kx + sx * k) * wy + (ky + sl * l)] = dx * dy * sum;
    }
  // S m on the grid padded by the reach r: along y on each row, then along x on each column.
  const Sharpening c = sharpening(s);
  const int r = sharpening_reach(c), py = ny + 2 * r, px = nx + 2 * r;
  std::vector<double> rows(static_cast<size_t>(nx) * py), a(static_cast<size_t>(px) * py);
  for (int i = 0; i < nx; ++i) {
    const std::vector<double> row = sharpened_line(m + static_cast<size_t>(i) * ny, ny, 1, c);
    std::copy(row.begin(), row.end(), rows.begin() + static_cast<size_t>(i) * py);
  }
  for (int j = 0; j < py; ++j) {
    const std::vector<double> col = sharpened_line(rows.data() + j, nx, py, c);
    for (int i = 0; i < px; ++i) a[static_cast<size_t>(i) * py + j] = col[i];
  }
  double sum = 0.0;
  for (int i = -r; i < nx + r; ++i)
    for (int j = -r; j < ny + r; ++j) {
      const double ai = a[static_cast<size_t>(i + r) * py + (j + r)];
      if (ai == 0.0) continue;
      for (int p = std::max(0, i - kx); p <= std::min(nx - 1, i + kx); ++p)
        for (int q = std::max(0, j - ky); q <= std::min(ny - 1, j + ky); ++q)
          sum += ai * m[static_cast<size_t>(p) * ny + q] *
                 w[static_cast<size_t>(p - i + kx) * wy + (q - j + ky)];
    }
  return sum;
}

}  // namespace mfswarm
