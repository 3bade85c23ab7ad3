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
constexpr double kTailCut = 1e-30;  // [-], relative to the peak density
constexpr int kRowPiece = 4;        // rows the members take at a time [-]
}  // namespace

FpkStepper::FpkStepper(FpkScheme scheme, int nx, int ny, double dx, double dy, double nu)
    : scheme_(scheme),
      nx_(nx),
      ny_(ny),
      dims_(ny > 1 ? 2 : 1),
      dx_(dx),
      dy_(dy),
      nu_(nu),
      fx_(static_cast<size_t>(ny) * (nx + 1)),
      fy_(dims_ == 2 ? static_cast<size_t>(nx) * (ny + 1) : 0),
      keep_(static_cast<size_t>(nx) * ny),
      b_(static_cast<size_t>(dims_) * nx * ny),
      u1_(static_cast<size_t>(nx) * ny),
      u2_(static_cast<size_t>(nx) * ny),
      u3_(static_cast<size_t>(nx) * ny) {
  set_workers(nullptr);
}

void FpkStepper::set_workers(Workers* w) {
  workers_ = w;
  const int L = std::max(nx_, ny_);
  lines_.resize(w ? w->size() : 1);
  for (Line& s : lines_) {
    s.m.resize(kColumnBatch * L);
    s.b.resize(kColumnBatch * L);
    s.pad.resize(L + 6);
    s.lo.resize(L);
    s.hi.resize(L);
    s.f.resize(kColumnBatch * (L + 1));
  }
}

void FpkStepper::set_rusanov(double alpha_x, double alpha_y) {
  rusanov_[0] = alpha_x;
  rusanov_[1] = alpha_y;
}

MFSWARM_CLONES void FpkStepper::line_fluxes(const double* m, const double* b, int n, double h,
                                            double alpha, double* f, Line& s) const {
  const double dnu = nu_ / h;
  // Only faces near the occupied cells carry flux: face k sees cells k-3 .. k+2, so with
  // m = 0 outside [first, last] every other face flux is exactly zero (walls included).
  int first = 0, last = n - 1;
  while (first < n && m[first] == 0.0) ++first;
  while (last >= 0 && m[last] == 0.0) --last;
  std::fill(f, f + n + 1, 0.0);
  if (first > last) return;  // an empty line
  const int k0 = std::max(1, first - 2), k1 = std::min(n - 1, last + 3);
  if (scheme_ == FpkScheme::upwind && alpha > 0.0) {
    // Rusanov with cell-centre drift and a constant speed alpha >= |b|: the transpose of the
    // HJB's global Lax–Friedrichs flux (transport.hpp).
    for (int k = k0; k <= k1; ++k)
      f[k] = 0.5 * (b[k - 1] + alpha) * m[k - 1] + 0.5 * (b[k] - alpha) * m[k] -
             dnu * (m[k] - m[k - 1]);
    return;
  }
  if (scheme_ == FpkScheme::upwind) {
    // Donor cell with cell-centre drift: F = b_(f-1)^+ m_(f-1) + b_f^- m_f, the transpose of the
    // upwind HJB operator.
    for (int k = k0; k <= k1; ++k)
      f[k] =
          std::max(b[k - 1], 0.0) * m[k - 1] + std::min(b[k], 0.0) * m[k] - dnu * (m[k] - m[k - 1]);
    return;
  }
  double* p = s.pad.data();
  for (int i = 0; i < n; ++i) p[i + 3] = m[i];
  for (int g = 0; g < 3; ++g) {  // mirror ghosts: the wall reflects
    p[2 - g] = m[g];
    p[n + 3 + g] = m[n - 1 - g];
  }
  // p[k + 3] = m_k; face k lies between m_(k-1) = p[k + 2] and m_k = p[k + 3].
  // Upwind states from each cell's window (branch-free, so the loop vectorises): lo[j] is
  // the value at the left face of cell j seen from j, hi[j] the value at its right face.
  double* lo = s.lo.data();
  double* hi = s.hi.data();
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

void FpkStepper::euler(const double* m, const double* b, double dt, double* out) {
  const int nx = nx_, ny = ny_, n = nx * ny;
  double* fx = fx_.data();
  // Positivity: a cell gives away at most what it holds, sum over faces of dt/h * outflow <= m_i;
  // the factor 1 - 1e-12 keeps the rounding of m_i - outflow from going below zero.
  const double rx = dt / dx_;
  if (dims_ == 1) {
    double* f = fx;
    line_fluxes(m, b, n, dx_, rusanov_[0], f, lines_[0]);
    for (int i = 0; i < n; ++i) {
      const double out_flow = rx * (std::max(f[i + 1], 0.0) + std::max(-f[i], 0.0));
      keep_[i] = out_flow > m[i] ? (1.0 - 1e-12) * std::max(m[i], 0.0) / out_flow : 1.0;
    }
    for (int k = 1; k < n; ++k) f[k] *= f[k] > 0.0 ? keep_[k - 1] : keep_[k];
    for (int i = 0; i < n; ++i) out[i] = m[i] - rx * (f[i + 1] - f[i]);
    return;
  }
  const double ry = dt / dy_;
  // x faces along every column, y faces along every row, then the update. The face passes take
  // pieces in turn: only the lines through the swarm carry work.
  run_pieces(workers_, ny, kColumnBatch,
             [&](int j0, int j1, int t) { x_faces(m, b, j0, j1, lines_[t]); });
  run_pieces(workers_, nx, kRowPiece,
             [&](int i0, int i1, int t) { y_faces(m, b, rx, ry, i0, i1, lines_[t]); });
  run_range(workers_, nx, [&](int i0, int i1, int) { update(m, rx, ry, i0, i1, out); });
}

// Columns gathered kColumnBatch at a time (a cache line of every row) and their faces scattered
// back by face row, fx[k ny + j] for face k of column j, so that the row passes read them
// contiguously.
MFSWARM_CLONES void FpkStepper::x_faces(const double* m, const double* b, int j0, int j1, Line& s) {
  const int nx = nx_, ny = ny_;
  double* fx = fx_.data();
  for (int jb = j0; jb < j1; jb += kColumnBatch) {
    const int w = std::min(kColumnBatch, j1 - jb);
    bool any[kColumnBatch] = {};
    for (int i = 0; i < nx; ++i) {
      const size_t k = static_cast<size_t>(i) * ny + jb;
      for (int q = 0; q < w; ++q) {
        const size_t o = static_cast<size_t>(q) * nx + i;
        s.m[o] = m[k + q];
        s.b[o] = b[k + q];
        any[q] = any[q] || s.m[o] != 0.0;
      }
    }
    for (int q = 0; q < w; ++q) {
      double* f = s.f.data() + static_cast<size_t>(q) * (nx + 1);
      const size_t o = static_cast<size_t>(q) * nx;
      if (any[q])
        line_fluxes(s.m.data() + o, s.b.data() + o, nx, dx_, rusanov_[0], f, s);
      else
        std::fill(f, f + nx + 1, 0.0);
    }
    for (int k = 0; k <= nx; ++k)
      for (int q = 0; q < w; ++q)
        fx[static_cast<size_t>(k) * ny + jb + q] = s.f[static_cast<size_t>(q) * (nx + 1) + k];
  }
}

// The y faces of each row, then its cells' outflow scaling (their x faces are all known).
MFSWARM_CLONES void FpkStepper::y_faces(const double* m, const double* b, double rx, double ry,
                                        int i0, int i1, Line& s) {
  const int ny = ny_, n = nx_ * ny_;
  const double* fx = fx_.data();
  for (int i = i0; i < i1; ++i) {
    double* fyi = fy_.data() + static_cast<size_t>(i) * (ny + 1);
    line_fluxes(m + static_cast<size_t>(i) * ny, b + n + static_cast<size_t>(i) * ny, ny, dy_,
                rusanov_[1], fyi, s);
    const double* left = fx + static_cast<size_t>(i) * ny;  // face i of every column
    const double* right = left + ny;                        // face i + 1
    for (int j = 0; j < ny; ++j) {
      const size_t c = static_cast<size_t>(i) * ny + j;
      const double out_flow = rx * (std::max(right[j], 0.0) + std::max(-left[j], 0.0)) +
                              ry * (std::max(fyi[j + 1], 0.0) + std::max(-fyi[j], 0.0));
      keep_[c] = out_flow > m[c] ? (1.0 - 1e-12) * std::max(m[c], 0.0) / out_flow : 1.0;
    }
  }
}

// Each face flux scaled by its donor cell's factor, and the update, row by row. The x faces are
// shared with the neighbouring rows, so they are scaled where they are read (the same product as
// in place) and fx itself is left as it is.
MFSWARM_CLONES void FpkStepper::update(const double* m, double rx, double ry, int i0, int i1,
                                       double* out) {
  const int nx = nx_, ny = ny_;
  const double* fx = fx_.data();
  const double* ki = keep_.data();
  auto scaled_x = [&](int j, int k) {  // face k of column j
    const double f = fx[static_cast<size_t>(k) * ny + j];
    if (k < 1 || k >= nx) return f;
    return f * (f > 0.0 ? ki[static_cast<size_t>(k - 1) * ny + j]
                        : ki[static_cast<size_t>(k) * ny + j]);
  };
  for (int i = i0; i < i1; ++i) {
    double* f = fy_.data() + static_cast<size_t>(i) * (ny + 1);
    const double* kp = ki + static_cast<size_t>(i) * ny;
    for (int k = 1; k < ny; ++k) f[k] *= f[k] > 0.0 ? kp[k - 1] : kp[k];
    for (int j = 0; j < ny; ++j) {
      const size_t c = static_cast<size_t>(i) * ny + j;
      out[c] = m[c] - rx * (scaled_x(j, i + 1) - scaled_x(j, i)) - ry * (f[j + 1] - f[j]);
    }
  }
}

int FpkStepper::step(double* m, const double* b0, const double* b1, double dt) {
  const detail::FlushDenormals flush;
  const int n = nx_ * ny_;
  // Every loop below writes only its own cells (the maxima are exact in any order), so the
  // plane's run on the team gives the same bits for any thread count.
  Workers* team = cell_team(workers_, dims_);
  for (Line& l : lines_) l.drift_x = l.drift_y = l.peak = 0.0;
  run_range(team, n, [&](int i0, int i1, int t) {
    double bx = 0.0, by = 0.0;
    for (int i = i0; i < i1; ++i) bx = std::max({bx, std::abs(b0[i]), std::abs(b1[i])});
    if (dims_ == 2)
      for (int i = i0; i < i1; ++i) by = std::max({by, std::abs(b0[n + i]), std::abs(b1[n + i])});
    lines_[t].drift_x = bx;
    lines_[t].drift_y = by;
  });
  double bx = rusanov_[0], by = rusanov_[1];  // a Rusanov flux moves at its own speed
  for (const Line& l : lines_) {
    bx = std::max(bx, l.drift_x);
    by = std::max(by, l.drift_y);
  }
  const double cfl = dims_ == 1 ? bx * dt / dx_ + 2.0 * nu_ * dt / (dx_ * dx_)
                                : bx * dt / dx_ + by * dt / dy_ +
                                      2.0 * nu_ * dt * (1.0 / (dx_ * dx_) + 1.0 / (dy_ * dy_));
  const int sub = std::max(1, static_cast<int>(std::ceil(cfl / max_cfl)));
  const double h = dt / sub;
  // m from a stage's result, recording each thread's peak for the tail cut below.
  auto finish = [&](auto&& value) {
    run_range(team, n, [&](int i0, int i1, int t) {
      double peak = 0.0;
      for (int i = i0; i < i1; ++i) {
        m[i] = value(i);
        peak = std::max(peak, m[i]);
      }
      lines_[t].peak = peak;
    });
  };
  auto drift_at = [&](double s) {  // s in [0, 1] over the whole step
    run_range(team, n, [&](int i0, int i1, int) {
      for (int d = 0; d < dims_; ++d)
        for (int i = d * n + i0; i < d * n + i1; ++i) b_[i] = b0[i] + s * (b1[i] - b0[i]);
    });
    return b_.data();
  };
  for (int q = 0; q < sub; ++q) {
    const double s0 = static_cast<double>(q) / sub, s1 = static_cast<double>(q + 1) / sub;
    if (scheme_ == FpkScheme::upwind) {
      euler(m, drift_at(s0), h, u1_.data());
      finish([&](int i) { return u1_[i]; });
      continue;
    }
    // SSP-RK3 (Shu & Osher): convex combinations of forward-Euler stages.
    euler(m, drift_at(s0), h, u1_.data());
    euler(u1_.data(), drift_at(s1), h, u2_.data());
    run_range(team, n, [&](int i0, int i1, int) {
      for (int i = i0; i < i1; ++i) u2_[i] = 0.75 * m[i] + 0.25 * u2_[i];
    });
    euler(u2_.data(), drift_at(0.5 * (s0 + s1)), h, u3_.data());
    finish([&](int i) { return m[i] / 3.0 + 2.0 / 3.0 * u3_[i]; });
  }
  // Tails below 1e-30 of the peak are set to zero: WENO's stencil would otherwise spread values
  // near 1e-300 over the whole domain and every step would work on all cells. The mass removed
  // is at most n * 1e-30 of the peak's, far below the rounding of the mass itself.
  double peak = 0.0;
  for (const Line& l : lines_) peak = std::max(peak, l.peak);
  const double cut = kTailCut * peak;
  run_range(team, n, [&](int i0, int i1, int) {
    for (int i = i0; i < i1; ++i) m[i] = m[i] < cut ? 0.0 : m[i];
  });
  return sub;
}

}  // namespace mfswarm
