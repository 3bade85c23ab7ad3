#include <algorithm>
#include <cmath>
#include <functional>

#include "denormals.hpp"
#include "mfswarm/core/clones.hpp"
#include "mfswarm/mfg/transport.hpp"
#include "mfswarm/mfg/workers.hpp"
#include "reconstruct.hpp"

namespace mfswarm {
namespace {

inline double minmod(double a, double b) {
  return a * b <= 0.0 ? 0.0 : (std::abs(a) < std::abs(b) ? a : b);
}

}  // namespace

HjbStepper::HjbStepper(FpkScheme scheme, int nx, int ny, double dx, double dy, double nu,
                       double wind_x, double wind_y)
    : scheme_(scheme),
      nx_(nx),
      ny_(ny),
      dims_(ny > 1 ? 2 : 1),
      dx_(dx),
      dy_(dy),
      nu_(nu),
      wind_x_(wind_x),
      wind_y_(wind_y),
      acc_(static_cast<size_t>(nx) * ny),
      c_(static_cast<size_t>(nx) * ny),
      M_(static_cast<size_t>(nx) * ny),
      G_(static_cast<size_t>(dims_) * nx * ny),
      u1_(static_cast<size_t>(nx) * ny),
      u2_(static_cast<size_t>(nx) * ny),
      u3_(static_cast<size_t>(nx) * ny) {
  set_workers(nullptr);
}

void HjbStepper::set_workers(Workers* w) {
  workers_ = w;
  const int L = std::max(nx_, ny_);
  lines_.resize(w ? w->size() : 1);
  for (Line& s : lines_) {
    for (auto* v : {&s.psi, &s.c, &s.M, &s.G, &s.acc, &s.p}) v->resize(kColumnBatch * L);
    s.pad.resize(L + 6);
    s.diff.resize(L + 5);
    s.pm.resize(L + 1);
    s.pp.resize(L + 1);
  }
}

// In backward time tau = T - t the HJB reads psi_tau + Hc(psi_x) = nu psi_xx with the convex
// Hc(p) = -H(p) = -c - A p + (p - G)^2 / (2M), minimal at pbar = G + A M. Godunov's flux for a
// convex Hamiltonian: Hc_G(p-, p+) = max(Hc(max(p-, pbar)), Hc(min(p+, pbar))). Since
// Hc'(p) = -(A + v*(p)) = -b, it takes the backward difference p- where b < 0: psi at x looks
// downstream, where a UAV at x is carried.
MFSWARM_CLONES void HjbStepper::line(const double* psi, const double* c, const double* M,
                                     const double* G, double A, int n, double h, double* acc,
                                     double* p, Line& s) const {
  double* q = s.pad.data();
  for (int i = 0; i < n; ++i) q[i + 3] = psi[i];
  for (int g = 0; g < 3; ++g) {  // mirror ghosts: psi_x = 0 at the walls (reflection)
    q[2 - g] = psi[g];
    q[n + 3 + g] = psi[n - 1 - g];
  }
  double* d = s.diff.data();  // d[j] = (q[j+1] - q[j]) / h; backward difference at cell i: d[i+2]
  const double inv = 1.0 / h;
  for (int j = 0; j < n + 5; ++j) d[j] = (q[j + 1] - q[j]) * inv;
  // One-sided derivatives p- and p+ at every cell, in branch-free loops.
  double* pm = s.pm.data();
  double* pp = s.pp.data();
  switch (scheme_) {
    case FpkScheme::upwind:
      for (int i = 0; i < n; ++i) {
        pm[i] = d[i + 2];
        pp[i] = d[i + 3];
      }
      break;
    case FpkScheme::muscl:
      for (int i = 0; i < n; ++i) {
        pm[i] = d[i + 2] + 0.5 * minmod(d[i + 2] - d[i + 1], d[i + 3] - d[i + 2]);
        pp[i] = d[i + 3] - 0.5 * minmod(d[i + 3] - d[i + 2], d[i + 4] - d[i + 3]);
      }
      break;
    default:
      // The window d[j .. j+4] gives p-_j (Jiang & Peng) and, mirrored, p+_(j-1).
      for (int j = 0; j <= n; ++j) {
        double l, r;
        detail::weno5_pair(d[j], d[j + 1], d[j + 2], d[j + 3], d[j + 4], l, r);
        pm[j] = l;  // pm has n + 1 slots; slot n is unused
        pp[j] = r;  // pp[j] holds p+_(j-1)
      }
      break;
  }
  const int shift = scheme_ == FpkScheme::weno5 ? 1 : 0;
  for (int i = 0; i < n; ++i) {
    const double pmi = pm[i], ppi = pp[i + shift];
    const double half_inv_m = 0.5 / M[i];
    const double pbar = G[i] + A * M[i];
    const double pl = std::max(pmi, pbar), pr = std::min(ppi, pbar);
    const double ci = c ? c[i] : 0.0;
    const double hl = -ci - A * pl + (pl - G[i]) * (pl - G[i]) * half_inv_m;
    const double hr = -ci - A * pr + (pr - G[i]) * (pr - G[i]) * half_inv_m;
    const double hg = hl >= hr ? hl : hr;
    if (p) p[i] = hl >= hr ? pl : pr;
    const double lap = (d[i + 3] - d[i + 2]) * inv;
    acc[i] = nu_ * lap - hg;
  }
}

void HjbStepper::euler(const double* psi, const double* c, const double* M, const double* G,
                       double dt, double* out, double* p) {
  const int nx = nx_, ny = ny_, n = nx * ny;
  if (dims_ == 1) {
    line(psi, c, M, G, wind_x_, n, dx_, acc_.data(), p, lines_[0]);
    for (int i = 0; i < n; ++i) out[i] = psi[i] + dt * acc_[i];
    return;
  }
  // x: along every column, with the running cost; y: along every row.
  run_range(workers_, ny,
            [&](int j0, int j1, int t) { x_lines(psi, c, M, G, j0, j1, p, lines_[t]); });
  run_range(workers_, nx,
            [&](int i0, int i1, int t) { y_lines(psi, M, G, dt, i0, i1, out, p, lines_[t]); });
}

// Columns are gathered kColumnBatch at a time, so that each row is read one cache line at a time;
// every column's arithmetic is the same as alone.
MFSWARM_CLONES void HjbStepper::x_lines(const double* psi, const double* c, const double* M,
                                        const double* G, int j0, int j1, double* p, Line& s) {
  const int nx = nx_, ny = ny_;
  for (int jb = j0; jb < j1; jb += kColumnBatch) {
    const int w = std::min(kColumnBatch, j1 - jb);
    for (int i = 0; i < nx; ++i) {
      const size_t k = static_cast<size_t>(i) * ny + jb;
      for (int q = 0; q < w; ++q) {
        const size_t b = static_cast<size_t>(q) * nx + i;
        s.psi[b] = psi[k + q];
        s.c[b] = c[k + q];
        s.M[b] = M[k + q];
        s.G[b] = G[k + q];
      }
    }
    for (int q = 0; q < w; ++q) {
      const size_t o = static_cast<size_t>(q) * nx;
      line(s.psi.data() + o, s.c.data() + o, s.M.data() + o, s.G.data() + o, wind_x_, nx, dx_,
           s.acc.data() + o, p ? s.p.data() + o : nullptr, s);
    }
    for (int i = 0; i < nx; ++i) {
      const size_t k = static_cast<size_t>(i) * ny + jb;
      for (int q = 0; q < w; ++q) {
        const size_t b = static_cast<size_t>(q) * nx + i;
        acc_[k + q] = s.acc[b];
        if (p) p[k + q] = s.p[b];
      }
    }
  }
}

MFSWARM_CLONES void HjbStepper::y_lines(const double* psi, const double* M, const double* G,
                                        double dt, int i0, int i1, double* out, double* p,
                                        Line& s) {
  const int ny = ny_, n = nx_ * ny_;
  for (int i = i0; i < i1; ++i) {
    const size_t o = static_cast<size_t>(i) * ny;
    line(psi + o, nullptr, M + o, G + n + o, wind_y_, ny, dy_, s.acc.data(),
         p ? p + n + o : nullptr, s);
    for (int j = 0; j < ny; ++j) out[o + j] = psi[o + j] + dt * (acc_[o + j] + s.acc[j]);
  }
}

MFSWARM_CLONES void HjbStepper::drift_bounds(const double* psi, const HamiltonianLevel& late,
                                             const HamiltonianLevel& early, int i0, int i1,
                                             Line& s) const {
  const int nx = nx_, ny = ny_, n = nx * ny;
  double bx = 0.0, by = 0.0;
  for (int i = i0; i < i1; ++i)
    for (int j = 0; j < ny; ++j) {
      const size_t k = static_cast<size_t>(i) * ny + j;
      const double px = (psi[static_cast<size_t>(std::min(i + 1, nx - 1)) * ny + j] -
                         psi[static_cast<size_t>(std::max(i - 1, 0)) * ny + j]) /
                        (2.0 * dx_);
      const double py =
          (psi[k - j + std::min(j + 1, ny - 1)] - psi[k - j + std::max(j - 1, 0)]) / (2.0 * dy_);
      for (const HamiltonianLevel* h : {&late, &early}) {
        bx = std::max(bx, std::abs(wind_x_ + (h->G[k] - px) / h->M[k]));
        by = std::max(by, std::abs(wind_y_ + (h->G[n + k] - py) / h->M[k]));
      }
    }
  s.drift_x = bx;
  s.drift_y = by;
}

void HjbStepper::gradient(const double* psi, const HamiltonianLevel& at, double* p) {
  // A zero step returns psi unchanged and records the selected gradient.
  euler(psi, at.c, at.M, at.G, 0.0, u3_.data(), p);
}

int HjbStepper::step(double* psi, const HamiltonianLevel& late, const HamiltonianLevel& early,
                     double dt, double* p_late) {
  const detail::FlushDenormals flush;
  const int nx = nx_, ny = ny_, n = nx * ny;
  // Substeps from the drift |A + v*| with the central gradient of psi and the larger of the levels.
  double cfl = 0.0;
  if (dims_ == 1) {
    double bmax = 0.0;
    for (int i = 0; i < n; ++i) {
      const double pc = (psi[std::min(i + 1, n - 1)] - psi[std::max(i - 1, 0)]) / (2.0 * dx_);
      for (const HamiltonianLevel* h : {&late, &early})
        bmax = std::max(bmax, std::abs(wind_x_ + (h->G[i] - pc) / h->M[i]));
    }
    cfl = bmax * dt / dx_ + 2.0 * nu_ * dt / (dx_ * dx_);
  } else {
    // Row by row on the workers; each keeps its own maxima (a max is exact in any order).
    for (Line& l : lines_) l.drift_x = l.drift_y = 0.0;
    run_range(workers_, nx,
              [&](int i0, int i1, int t) { drift_bounds(psi, late, early, i0, i1, lines_[t]); });
    double bx = 0.0, by = 0.0;
    for (const Line& l : lines_) {
      bx = std::max(bx, l.drift_x);
      by = std::max(by, l.drift_y);
    }
    cfl = bx * dt / dx_ + by * dt / dy_ + 2.0 * nu_ * dt * (1.0 / (dx_ * dx_) + 1.0 / (dy_ * dy_));
  }
  const int sub = std::max(1, static_cast<int>(std::ceil(cfl / max_cfl)));
  const double h = dt / sub;
  Workers* team = cell_team(workers_, dims_);  // the loops below write only their own cells
  // s = 0 at t + dt (late), s = 1 at t (early).
  // Coefficients at fraction s of the step; the levels themselves are used without a copy.
  struct Coeffs {
    const double *c, *M, *G;
  };
  auto coeffs = [&](double s) -> Coeffs {
    if (s == 0.0) return {late.c, late.M, late.G};
    if (s == 1.0) return {early.c, early.M, early.G};
    run_range(team, n, [&](int i0, int i1, int) {
      for (int i = i0; i < i1; ++i) {
        c_[i] = late.c[i] + s * (early.c[i] - late.c[i]);
        M_[i] = late.M[i] + s * (early.M[i] - late.M[i]);
      }
      for (int d = 0; d < dims_; ++d)
        for (int i = d * n + i0; i < d * n + i1; ++i)
          G_[i] = late.G[i] + s * (early.G[i] - late.G[i]);
    });
    return {c_.data(), M_.data(), G_.data()};
  };
  for (int q = 0; q < sub; ++q) {
    const double s0 = static_cast<double>(q) / sub, s1 = static_cast<double>(q + 1) / sub;
    Coeffs k = coeffs(s0);
    // The first stage sees psi(t + dt) with the late coefficients: its gradient is gradient().
    double* p = q == 0 ? p_late : nullptr;
    if (scheme_ == FpkScheme::upwind) {
      euler(psi, k.c, k.M, k.G, h, u1_.data(), p);
      std::copy(u1_.begin(), u1_.end(), psi);
      continue;
    }
    euler(psi, k.c, k.M, k.G, h, u1_.data(), p);
    k = coeffs(s1);
    euler(u1_.data(), k.c, k.M, k.G, h, u2_.data(), nullptr);
    run_range(team, n, [&](int i0, int i1, int) {
      for (int i = i0; i < i1; ++i) u2_[i] = 0.75 * psi[i] + 0.25 * u2_[i];
    });
    k = coeffs(0.5 * (s0 + s1));
    euler(u2_.data(), k.c, k.M, k.G, h, u3_.data(), nullptr);
    run_range(team, n, [&](int i0, int i1, int) {
      for (int i = i0; i < i1; ++i) psi[i] = psi[i] / 3.0 + 2.0 / 3.0 * u3_[i];
    });
  }
  return sub;
}

}  // namespace mfswarm
