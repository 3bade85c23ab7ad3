#include <algorithm>
#include <cmath>
#include <functional>

#include "denormals.hpp"
#include "mfswarm/airframe/hamiltonian.hpp"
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
    for (auto* v : {&s.psi, &s.c, &s.M, &s.G, &s.k, &s.acc, &s.p}) v->resize(kColumnBatch * L);
    s.pad.resize(L + 6);
    s.diff.resize(L + 5);
    s.pm.resize(L + 1);
    s.pp.resize(L + 1);
  }
}

void HjbStepper::set_hamiltonian(const Hamiltonian* h) {
  ham_ = h && !h->closed_form() ? h : nullptr;
  const size_t n = dims_ == 2 && ham_ ? static_cast<size_t>(nx_) * ny_ : 0;
  for (auto* v : {&xm_, &xp_, &xl_, &guess_hat_}) v->assign(n, 0.0);
  guess_.assign(ham_ ? static_cast<size_t>(nx_) * ny_ : 0, -1.0);
  std::fill(guess_hat_.begin(), guess_hat_.end(), -1.0);
  if (ham_) hold_ = ham_->hold_speed(std::abs(wind_x_));
}

int HjbStepper::shift() const { return scheme_ == FpkScheme::weno5 ? 1 : 0; }

// In backward time tau = T - t the HJB reads psi_tau + Hc(psi_x) = nu psi_xx with the convex
// Hc(p) = -H(p) = -c - A p + (p - G)^2 / (2M), minimal at pbar = G + A M. Godunov's flux for a
// convex Hamiltonian: Hc_G(p-, p+) = max(Hc(max(p-, pbar)), Hc(min(p+, pbar))). Since
// Hc'(p) = -(A + v*(p)) = -b, it takes the backward difference p- where b < 0: psi at x looks
// downstream, where a UAV at x is carried.
MFSWARM_CLONES void HjbStepper::derivatives(const double* psi, int n, double h, Line& s) const {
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
}

// In backward time tau = T - t the HJB reads psi_tau + Hc(psi_x) = nu psi_xx with the convex
// Hc(p) = -H(p), minimal at pbar, where the drift A + v*(p) vanishes. Godunov's flux for a convex
// Hamiltonian: Hc_G(p-, p+) = max(Hc(max(p-, pbar)), Hc(min(p+, pbar))). Since
// Hc'(p) = -(A + v*(p)) = -b, it takes the backward difference p- where b < 0: psi at x looks
// downstream, where a UAV at x is carried. The closed form has Hc(p) = -c - A p + (p - G)^2 / (2M)
// and pbar = G + A M; an airframe's pbar = G + sign(A) omega_A with omega_A its hold slope
// (HoldPoint); when no speed holds against the wind, b has one sign and the flux is pure upwind.
MFSWARM_CLONES void HjbStepper::line(const double* psi, const double* c, const double* M,
                                     const double* G, const double* k, double A, int n, double h,
                                     double* acc, double* p, Line& s) const {
  derivatives(psi, n, h, s);
  const double* d = s.diff.data();
  const double inv = 1.0 / h;
  const double* pm = s.pm.data();
  const double* pp = s.pp.data() + shift();
  if (ham_ == nullptr) {
    for (int i = 0; i < n; ++i) {
      const double pmi = pm[i], ppi = pp[i];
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
    return;
  }
  double* guess = guess_.data();  // the line is the whole grid (dims 1)
  for (int i = 0; i < n; ++i) {
    const double ci = c ? c[i] : 0.0, q = M[i], kk = k[i], g = G[i];
    auto hc = [&](double pv) {
      const SpeedMin m = ham_->speed(kk, q, std::abs(g - pv), guess[i]);
      guess[i] = m.speed;
      return -ci - A * pv - m.value;
    };
    const HoldPoint hold = ham_->hold(hold_, kk, q);
    double hg, sel;
    if (!hold.exists) {  // the drift has the wind's sign whatever the gradient
      sel = A < 0.0 ? pm[i] : pp[i];
      hg = hc(sel);
    } else {
      const double pbar = A > 0.0 ? g + hold.slope : (A < 0.0 ? g - hold.slope : g);
      const double hbar = -ci - A * pbar - hold.value;
      const double pl = std::max(pm[i], pbar), pr = std::min(pp[i], pbar);
      const double hl = pl == pbar ? hbar : hc(pl);
      const double hr = pr == pbar ? hbar : hc(pr);
      hg = hl >= hr ? hl : hr;
      sel = hl >= hr ? pl : pr;
    }
    if (p) p[i] = sel;
    acc[i] = nu_ * (d[i + 3] - d[i + 2]) * inv - hg;
  }
}

void HjbStepper::euler(const HamiltonianLevel& at, const double* psi, double dt, double* out,
                       double* p) {
  const int nx = nx_, ny = ny_, n = nx * ny;
  if (dims_ == 1) {
    line(psi, at.c, at.M, at.G, at.k, wind_x_, n, dx_, acc_.data(), p, lines_[0]);
    for (int i = 0; i < n; ++i) out[i] = psi[i] + dt * acc_[i];
    return;
  }
  // x: along every column, with the running cost; y: along every row.
  run_range(workers_, ny, [&](int j0, int j1, int t) { x_lines(at, psi, j0, j1, p, lines_[t]); });
  run_range(workers_, nx,
            [&](int i0, int i1, int t) { y_lines(at, psi, dt, i0, i1, out, p, lines_[t]); });
}

// Columns are gathered kColumnBatch at a time, so that each row is read one cache line at a time;
// every column's arithmetic is the same as alone.
MFSWARM_CLONES void HjbStepper::x_lines(const HamiltonianLevel& at, const double* psi, int j0,
                                        int j1, double* p, Line& s) {
  const int nx = nx_, ny = ny_;
  const double* c = at.c;
  const double* M = at.M;
  const double* G = at.G;
  for (int jb = j0; jb < j1; jb += kColumnBatch) {
    const int w = std::min(kColumnBatch, j1 - jb);
    for (int i = 0; i < nx; ++i) {
      const size_t k = static_cast<size_t>(i) * ny + jb;
      for (int q = 0; q < w; ++q) {
        const size_t b = static_cast<size_t>(q) * nx + i;
        s.psi[b] = psi[k + q];
        if (ham_) continue;
        s.c[b] = c[k + q];
        s.M[b] = M[k + q];
        s.G[b] = G[k + q];
      }
    }
    if (ham_) {
      // An airframe's flux needs both axes at once: keep p_x-, p_x+ and psi_xx per cell.
      const double inv = 1.0 / dx_;
      for (int q = 0; q < w; ++q) {
        derivatives(s.psi.data() + static_cast<size_t>(q) * nx, nx, dx_, s);
        const double* pp = s.pp.data() + shift();
        for (int i = 0; i < nx; ++i) {
          const size_t k = static_cast<size_t>(i) * ny + jb + q;
          xm_[k] = s.pm[i];
          xp_[k] = pp[i];
          xl_[k] = (s.diff[i + 3] - s.diff[i + 2]) * inv;
        }
      }
      continue;
    }
    for (int q = 0; q < w; ++q) {
      const size_t o = static_cast<size_t>(q) * nx;
      line(s.psi.data() + o, s.c.data() + o, s.M.data() + o, s.G.data() + o, nullptr, wind_x_, nx,
           dx_, s.acc.data() + o, p ? s.p.data() + o : nullptr, s);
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

MFSWARM_CLONES void HjbStepper::y_lines(const HamiltonianLevel& at, const double* psi, double dt,
                                        int i0, int i1, double* out, double* p, Line& s) {
  const int ny = ny_, n = nx_ * ny_;
  for (int i = i0; i < i1; ++i) {
    if (ham_) {
      lax_friedrichs_row(at, psi, dt, i, out, p, s);
      continue;
    }
    const size_t o = static_cast<size_t>(i) * ny;
    line(psi + o, nullptr, at.M + o, at.G + n + o, nullptr, wind_y_, ny, dy_, s.acc.data(),
         p ? p + n + o : nullptr, s);
    for (int j = 0; j < ny; ++j) out[o + j] = psi[o + j] + dt * (acc_[o + j] + s.acc[j]);
  }
}

// H_LF = H(p_mid) + alpha_x (p_x+ - p_x-) / 2 + alpha_y (p_y+ - p_y-) / 2 with p_mid the mean of
// the one-sided gradients and alpha_a = |A_a| + V_hat, V_hat the speed V*(omega) at the largest
// |G - p| over the four corners of the box [p_x-, p_x+] x [p_y-, p_y+]: |G - p| is convex in p
// and V* non-decreasing, so every p of the box has |A_a + v*_a(p)| <= alpha_a, and the flux is
// monotone. Under `upwind` V_hat = V_cap (the Rusanov FPK's constant speed).
MFSWARM_CLONES void HjbStepper::lax_friedrichs_row(const HamiltonianLevel& at, const double* psi,
                                                   double dt, int i, double* out, double* p,
                                                   Line& s) const {
  const int ny = ny_, n = nx_ * ny_;
  const size_t o = static_cast<size_t>(i) * ny;
  derivatives(psi + o, ny, dy_, s);
  const double* pp = s.pp.data() + shift();
  const double inv = 1.0 / dy_;
  const bool global = scheme_ == FpkScheme::upwind;
  for (int j = 0; j < ny; ++j) {
    const size_t c = o + j;
    const double mx = xm_[c], px = xp_[c], my = s.pm[j], py = pp[j];
    const double gx = at.G[c], gy = at.G[n + c], kk = at.k[c], q = at.M[c];
    const double ax = 0.5 * (mx + px), ay = 0.5 * (my + py);
    double ux, uy;
    const double h = ham_->minimise(kk, q, gx - ax, gy - ay, ux, uy, guess_[c]);
    double vhat = ham_->speed_cap();
    if (!global) {
      double omega = 0.0;
      for (double bx : {mx, px})
        for (double by : {my, py}) omega = std::max(omega, std::hypot(gx - bx, gy - by));
      vhat = ham_->speed(kk, q, omega, guess_hat_[c]).speed;
      guess_hat_[c] = vhat;
    }
    const double alpha_x = std::abs(wind_x_) + vhat, alpha_y = std::abs(wind_y_) + vhat;
    const double hlf = at.c[c] + wind_x_ * ax + wind_y_ * ay + h + 0.5 * alpha_x * (px - mx) +
                       0.5 * alpha_y * (py - my);
    const double lap = xl_[c] + (s.diff[j + 3] - s.diff[j + 2]) * inv;
    out[c] = psi[c] + dt * (nu_ * lap + hlf);
    if (p) {
      p[c] = ax;
      p[n + c] = ay;
    }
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
      const double* up = psi + static_cast<size_t>(std::min(i + 1, nx - 1)) * ny + j;
      const double* down = psi + static_cast<size_t>(std::max(i - 1, 0)) * ny + j;
      const double px = (*up - *down) / (2.0 * dx_);
      const double py =
          (psi[k - j + std::min(j + 1, ny - 1)] - psi[k - j + std::max(j - 1, 0)]) / (2.0 * dy_);
      if (ham_ == nullptr) {
        for (const HamiltonianLevel* h : {&late, &early}) {
          bx = std::max(bx, std::abs(wind_x_ + (h->G[k] - px) / h->M[k]));
          by = std::max(by, std::abs(wind_y_ + (h->G[n + k] - py) / h->M[k]));
        }
        continue;
      }
      // The Lax–Friedrichs speeds (lax_friedrichs_row) from the first-order one-sided gradients.
      double vhat = ham_->speed_cap();
      if (scheme_ != FpkScheme::upwind) {
        const double fx[2] = {(psi[k] - *down) / dx_, (*up - psi[k]) / dx_};
        const double fy[2] = {(psi[k] - psi[k - j + std::max(j - 1, 0)]) / dy_,
                              (psi[k - j + std::min(j + 1, ny - 1)] - psi[k]) / dy_};
        vhat = 0.0;
        for (const HamiltonianLevel* h : {&late, &early}) {
          double omega = 0.0;
          for (double ax : fx)
            for (double ay : fy)
              omega = std::max(omega, std::hypot(h->G[k] - ax, h->G[n + k] - ay));
          vhat = std::max(vhat, ham_->speed_bound(h->k[k], h->M[k], omega));
        }
      }
      bx = std::max(bx, std::abs(wind_x_) + vhat);
      by = std::max(by, std::abs(wind_y_) + vhat);
    }
  s.drift_x = bx;
  s.drift_y = by;
}

void HjbStepper::gradient(const double* psi, const HamiltonianLevel& at, double* p) {
  // A zero step returns psi unchanged and records the selected gradient.
  euler(at, psi, 0.0, u3_.data(), p);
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
      for (const HamiltonianLevel* h : {&late, &early}) {
        // An airframe's drift is bounded without a minimisation (speed_bound).
        const double v = ham_ ? ham_->speed_bound(h->k[i], h->M[i], std::abs(h->G[i] - pc))
                              : (h->G[i] - pc) / h->M[i];
        bmax = std::max(bmax, ham_ ? std::abs(wind_x_) + v : std::abs(wind_x_ + v));
      }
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
  // Coefficients at fraction s of the step; the levels themselves are used without a copy. The
  // energy weight k does not change with time.
  auto coeffs = [&](double s) -> HamiltonianLevel {
    if (s == 0.0) return late;
    if (s == 1.0) return early;
    run_range(team, n, [&](int i0, int i1, int) {
      for (int i = i0; i < i1; ++i) {
        c_[i] = late.c[i] + s * (early.c[i] - late.c[i]);
        M_[i] = late.M[i] + s * (early.M[i] - late.M[i]);
      }
      for (int d = 0; d < dims_; ++d)
        for (int i = d * n + i0; i < d * n + i1; ++i)
          G_[i] = late.G[i] + s * (early.G[i] - late.G[i]);
    });
    return {c_.data(), M_.data(), G_.data(), late.k};
  };
  for (int q = 0; q < sub; ++q) {
    const double s0 = static_cast<double>(q) / sub, s1 = static_cast<double>(q + 1) / sub;
    HamiltonianLevel k = coeffs(s0);
    // The first stage sees psi(t + dt) with the late coefficients: its gradient is gradient().
    double* p = q == 0 ? p_late : nullptr;
    if (scheme_ == FpkScheme::upwind) {
      euler(k, psi, h, u1_.data(), p);
      std::copy(u1_.begin(), u1_.end(), psi);
      continue;
    }
    euler(k, psi, h, u1_.data(), p);
    k = coeffs(s1);
    euler(k, u1_.data(), h, u2_.data(), nullptr);
    run_range(team, n, [&](int i0, int i1, int) {
      for (int i = i0; i < i1; ++i) u2_[i] = 0.75 * psi[i] + 0.25 * u2_[i];
    });
    k = coeffs(0.5 * (s0 + s1));
    euler(k, u2_.data(), h, u3_.data(), nullptr);
    run_range(team, n, [&](int i0, int i1, int) {
      for (int i = i0; i < i1; ++i) psi[i] = psi[i] / 3.0 + 2.0 / 3.0 * u3_[i];
    });
  }
  return sub;
}

}  // namespace mfswarm
