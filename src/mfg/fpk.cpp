#include <algorithm>
#include <cmath>

#include "denormals.hpp"
#include "mfswarm/mfg/transport.hpp"
#include "reconstruct.hpp"

namespace mfswarm {
namespace {
constexpr double kTailCut = 1e-30;  // [-], relative to the peak density
}  // namespace

FpkStepper::FpkStepper(FpkScheme scheme, int n, double dx, double nu)
    : scheme_(scheme),
      n_(n),
      dx_(dx),
      nu_(nu),
      pad_(n + 6),
      flux_(n + 1),
      keep_(n),
      lo_(n),
      hi_(n),
      b_(n),
      u1_(n),
      u2_(n),
      u3_(n) {}

void FpkStepper::euler(const double* m, const double* b, double dt, double* out) {
  const int n = n_;
  double* f = flux_.data();
  const double dnu = nu_ / dx_;
  // Only faces near the occupied cells carry flux: face k sees cells k-3 .. k+2, so with
  // m = 0 outside [first, last] every other face flux is exactly zero (walls included).
  int first = 0, last = n - 1;
  while (first < n && m[first] == 0.0) ++first;
  while (last >= 0 && m[last] == 0.0) --last;
  std::fill(f, f + n + 1, 0.0);
  if (first > last) {  // empty domain
    std::copy(m, m + n, out);
    return;
  }
  const int k0 = std::max(1, first - 2), k1 = std::min(n - 1, last + 3);
  if (scheme_ == FpkScheme::upwind) {
    // Donor cell with cell-centre drift: F = b_(f-1)^+ m_(f-1) + b_f^- m_f, the transpose of the
    // upwind HJB operator.
    for (int k = k0; k <= k1; ++k)
      f[k] =
          std::max(b[k - 1], 0.0) * m[k - 1] + std::min(b[k], 0.0) * m[k] - dnu * (m[k] - m[k - 1]);
  } else {
    double* p = pad_.data();
    for (int i = 0; i < n; ++i) p[i + 3] = m[i];
    for (int g = 0; g < 3; ++g) {  // mirror ghosts: the wall reflects
      p[2 - g] = m[g];
      p[n + 3 + g] = m[n - 1 - g];
    }
    // p[k + 3] = m_k; face k lies between m_(k-1) = p[k + 2] and m_k = p[k + 3].
    // Upwind states from each cell's window (branch-free, so the loop vectorises): lo_[j] is
    // the value at the left face of cell j seen from j, hi_[j] the value at its right face.
    double* lo = lo_.data();
    double* hi = hi_.data();
    const int j0 = k0 - 1, j1 = k1;  // cells whose states faces k0 .. k1 use
    if (scheme_ == FpkScheme::weno5) {
      for (int j = j0; j <= j1; ++j)
        detail::weno5_pair(p[j + 1], p[j + 2], p[j + 3], p[j + 4], p[j + 5], hi[j], lo[j]);
    } else {
      for (int j = j0; j <= j1; ++j) {
        hi[j] = detail::muscl(p[j + 2], p[j + 3], p[j + 4]);
        lo[j] = detail::muscl(p[j + 4], p[j + 3], p[j + 2]);
      }
    }
    for (int k = k0; k <= k1; ++k) {
      // Face drift, fourth-order interpolation inside, second-order next to the walls.
      const double bf = (k >= 2 && k <= n - 2)
                            ? (9.0 * (b[k - 1] + b[k]) - b[k - 2] - b[k + 1]) / 16.0
                            : 0.5 * (b[k - 1] + b[k]);
      const double mf = bf >= 0.0 ? hi[k - 1] : lo[k];
      f[k] = bf * mf - dnu * (p[k + 3] - p[k + 2]);
    }
  }
  // Positivity: a cell gives away at most what it holds, dt/dx * outflow_i <= m_i; the factor
  // 1 - 1e-12 keeps the rounding of m_i - dt/dx * outflow_i from going below zero.
  const double r = dt / dx_;
  for (int i = 0; i < n; ++i) {
    const double out_flow = r * (std::max(f[i + 1], 0.0) + std::max(-f[i], 0.0));
    keep_[i] = out_flow > m[i] ? (1.0 - 1e-12) * std::max(m[i], 0.0) / out_flow : 1.0;
  }
  for (int k = 1; k < n; ++k) f[k] *= f[k] > 0.0 ? keep_[k - 1] : keep_[k];
  for (int i = 0; i < n; ++i) out[i] = m[i] - r * (f[i + 1] - f[i]);
}

int FpkStepper::step(double* m, const double* b0, const double* b1, double dt) {
  const detail::FlushDenormals flush;
  const int n = n_;
  double bmax = 0.0;
  for (int i = 0; i < n; ++i) bmax = std::max({bmax, std::abs(b0[i]), std::abs(b1[i])});
  const double cfl = bmax * dt / dx_ + 2.0 * nu_ * dt / (dx_ * dx_);
  const int sub = std::max(1, static_cast<int>(std::ceil(cfl / max_cfl)));
  const double h = dt / sub;
  auto drift_at = [&](double s) {  // s in [0, 1] over the whole step
    for (int i = 0; i < n; ++i) b_[i] = b0[i] + s * (b1[i] - b0[i]);
    return b_.data();
  };
  for (int q = 0; q < sub; ++q) {
    const double s0 = static_cast<double>(q) / sub, s1 = static_cast<double>(q + 1) / sub;
    if (scheme_ == FpkScheme::upwind) {
      euler(m, drift_at(s0), h, u1_.data());
      std::copy(u1_.begin(), u1_.end(), m);
      continue;
    }
    // SSP-RK3 (Shu & Osher): convex combinations of forward-Euler stages.
    euler(m, drift_at(s0), h, u1_.data());
    euler(u1_.data(), drift_at(s1), h, u2_.data());
    for (int i = 0; i < n; ++i) u2_[i] = 0.75 * m[i] + 0.25 * u2_[i];
    euler(u2_.data(), drift_at(0.5 * (s0 + s1)), h, u3_.data());
    for (int i = 0; i < n; ++i) m[i] = m[i] / 3.0 + 2.0 / 3.0 * u3_[i];
  }
  // Tails below 1e-30 of the peak are set to zero: WENO's stencil would otherwise spread values
  // near 1e-300 over the whole line and every step would work on all cells. The mass removed is
  // at most n * 1e-30 of the peak's, fourteen orders below the rounding of the mass itself.
  double peak = 0.0;
  for (int i = 0; i < n; ++i) peak = std::max(peak, m[i]);
  const double cut = kTailCut * peak;
  for (int i = 0; i < n; ++i) m[i] = m[i] < cut ? 0.0 : m[i];
  return sub;
}

}  // namespace mfswarm
