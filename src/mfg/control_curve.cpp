#include "mfswarm/mfg/control_curve.hpp"

#include <algorithm>
#include <cmath>

namespace mfswarm {
namespace {

// A symmetric dims x dims block (xx, xy, yy) times a vector, and its inverse times a vector.
inline void block_apply(int dims, const double* h, const double* x, double* y) {
  if (dims == 1) {
    y[0] = h[0] * x[0];
    return;
  }
  y[0] = h[0] * x[0] + h[1] * x[1];
  y[1] = h[1] * x[0] + h[2] * x[1];
}
inline void block_solve(int dims, const double* h, const double* x, double* y) {
  if (dims == 1) {
    y[0] = x[0] / h[0];
    return;
  }
  const double det = h[0] * h[2] - h[1] * h[1];
  y[0] = (h[2] * x[0] - h[1] * x[1]) / det;
  y[1] = (h[0] * x[1] - h[1] * x[0]) / det;
}
// A 1x1 or 2x2 block that can be inverted with a sound condition.
inline bool positive(int dims, const double* e) {
  if (dims == 1) return e[0] > 0.0;
  const double tr = e[0] + e[2], det = e[0] * e[2] - e[1] * e[1];
  return tr > 0.0 && det > 1e-14 * tr * tr;
}
// The curvature block of a running cost at u: radial along u, tangential across (isotropic at 0).
inline void curvature_block(int dims, const Curvature& c, double ux, double uy, double* h) {
  const double speed = std::hypot(ux, uy);
  if (dims == 1 || speed == 0.0) {
    h[0] = h[2] = c.radial;
    h[1] = 0.0;
    return;
  }
  const double ex = ux / speed, ey = uy / speed;
  h[0] = c.radial * ex * ex + c.tangential * ey * ey;
  h[1] = (c.radial - c.tangential) * ex * ey;
  h[2] = c.radial * ey * ey + c.tangential * ex * ex;
}

}  // namespace

CurveControl::CurveControl(FftConvolution& conv, int kernel, double w_f, const Hamiltonian& h,
                           int dims, int types)
    : conv_(conv),
      kernel_(kernel),
      w_f_(w_f),
      ham_(h),
      dims_(dims),
      n_(conv.size()),
      types_(types) {
  const size_t nd = static_cast<size_t>(types) * dims * n_;
  for (auto* v : {&u_, &r_, &z_, &d_, &ad_, &x_, &trial_}) v->assign(nd, 0.0);
  h_.assign(static_cast<size_t>(types) * n_ * 3, 0.0);
  work_.assign(n_, 0.0);
  qtrial_.assign(static_cast<size_t>(dims) * n_, 0.0);
}

void CurveControl::flock(const std::vector<CurveLevel>& L, const double* const* x, double* q2) {
  for (int d = 0; d < dims_; ++d) {
    const size_t o = static_cast<size_t>(d) * n_;
    for (int i = 0; i < n_; ++i) work_[i] = L[0].m[i] * x[0][o + i];
    for (int j = 1; j < types_; ++j)
      for (int i = 0; i < n_; ++i) work_[i] += L[j].m[i] * x[j][o + i];
    conv_.apply(kernel_, work_.data(), q2 + o);
    for (int i = 0; i < n_; ++i) q2[o + i] *= 2.0 * w_f_;
  }
}

void CurveControl::linearise(const std::vector<CurveLevel>& L, const double* const* v,
                             const double* q2, double& num, double& den) {
  const int n = n_;
  num = den = 0.0;
  for (int j = 0; j < types_; ++j) {
    const CurveLevel& l = L[j];
    double* uj = u_.data() + static_cast<size_t>(j) * dims_ * n;
    for (int i = 0; i < n; ++i) {
      const double wx = q2[i] - l.p[i];
      const double wy = dims_ == 2 ? q2[n + i] - l.p[n + i] : 0.0;
      double ux, uy;
      double guess = std::hypot(v[j][i], dims_ == 2 ? v[j][n + i] : 0.0);
      ham_.minimise(l.k[i], l.q[i], wx, wy, ux, uy, guess);
      const Curvature c = ham_.curvature(l.k[i], l.q[i], std::hypot(ux, uy));
      double* h = h_.data() + 3 * (static_cast<size_t>(j) * n + i);
      curvature_block(dims_, c, ux, uy, h);
      uj[i] = ux;
      if (dims_ == 2) uj[n + i] = uy;
      double r[2] = {ux - v[j][i], dims_ == 2 ? uy - v[j][n + i] : 0.0}, hr[2];
      block_apply(dims_, h, r, hr);
      double rr = r[0] * hr[0], pq = l.p[i] * l.p[i] + q2[i] * q2[i];
      if (dims_ == 2) {
        rr += r[1] * hr[1];
        pq += l.p[n + i] * l.p[n + i] + q2[n + i] * q2[n + i];
      }
      num += l.m[i] * rr;
      den += l.m[i] * pq / c.radial;
    }
  }
}

double CurveControl::residual(const std::vector<CurveLevel>& L, double* const* v, double* q2) {
  flock(L, v, q2);
  double num, den;
  linearise(L, v, q2, num, den);
  return num == 0.0 ? 0.0 : std::sqrt(num / (den > 0.0 ? den : 1.0));
}

void CurveControl::jacobi(const std::vector<CurveLevel>& L, const double* q2, double* const* v,
                          const double* const* warm) {
  const int n = n_, dims = dims_;
  double sm = 0.0, sa = 0.0, sp[2] = {0.0, 0.0}, smv[2] = {0.0, 0.0};
  for (int j = 0; j < types_; ++j) {
    const CurveLevel& l = L[j];
    for (int i = 0; i < n; ++i) {
      double ux, uy;
      double guess =
          warm && warm[j] ? std::hypot(warm[j][i], dims == 2 ? warm[j][n + i] : 0.0) : -1.0;
      ham_.minimise(l.k[i], l.q[i], q2[i] - l.p[i], dims == 2 ? q2[n + i] - l.p[n + i] : 0.0, ux,
                    uy, guess);
      v[j][i] = ux;
      if (dims == 2) v[j][n + i] = uy;
      sm += l.m[i];
      sa += l.m[i] * (l.k[i] + (l.q[i] - l.s2[i]));  // a type with an energy term at all
      for (int d = 0; d < dims; ++d) {
        sp[d] += l.m[i] * l.p[d * n + i];
        smv[d] += l.m[i] * v[j][d * n + i];
      }
    }
  }
  double c[2] = {0.0, 0.0};
  if (!(sa > 0.0)) {  // no energy term (w_e = 0): the least-norm member, <v> = 0
    for (int d = 0; d < dims; ++d) c[d] = sm > 0.0 ? -smv[d] / sm : 0.0;
  } else {
    // One Newton step on c for F(c) = <grad L(v + c) - s2 (v + c)> + <p> = 0, with
    // grad L(u) - s2 u = (H_t - s2) u and the Jacobian <H - s2>; a non-positive Jacobian (a
    // relaxed control) keeps c = 0. The curve is close to quadratic over the small c a sweep
    // needs, and the fixed point iterates.
    double f[2] = {sp[0], sp[1]}, e[3] = {0.0, 0.0, 0.0};
    for (int j = 0; j < types_; ++j) {
      const CurveLevel& l = L[j];
      for (int i = 0; i < n; ++i) {
        const double ux = v[j][i], uy = dims == 2 ? v[j][n + i] : 0.0;
        const Curvature cu = ham_.curvature(l.k[i], l.q[i], std::hypot(ux, uy));
        const double t = cu.tangential - l.s2[i];
        f[0] += l.m[i] * t * ux;
        if (dims == 2) f[1] += l.m[i] * t * uy;
        double h[3];
        curvature_block(dims, cu, ux, uy, h);
        e[0] += l.m[i] * (h[0] - l.s2[i]);
        e[1] += l.m[i] * h[1];
        e[2] += l.m[i] * (h[2] - l.s2[i]);
      }
    }
    if (positive(dims, e)) {
      double step[2] = {0.0, 0.0};
      block_solve(dims, e, f, step);
      c[0] = -step[0];
      c[1] = dims == 2 ? -step[1] : 0.0;
    }
  }
  for (int j = 0; j < types_; ++j)
    for (int d = 0; d < dims; ++d)
      for (int i = 0; i < n; ++i) v[j][d * n + i] += c[d];
}

ControlResult CurveControl::solve(const std::vector<CurveLevel>& L, double* const* v, double* q2,
                                  double tol, int max_iterations) {
  const int n = n_, dims = dims_, T = types_;
  const size_t per = static_cast<size_t>(dims) * n, nd = per * T;
  auto mass = [&](int j, int i) { return L[j].m[i]; };
  auto dot = [&](const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0.0;
    for (int j = 0; j < T; ++j)
      for (int d = 0; d < dims; ++d)
        for (int i = 0; i < n; ++i) {
          const size_t o = j * per + static_cast<size_t>(d) * n + i;
          s += mass(j, i) * a[o] * b[o];
        }
    return s;
  };
  auto ptrs = [&](std::vector<double>& a) {
    std::vector<double*> p(T);
    for (int j = 0; j < T; ++j) p[j] = a.data() + j * per;
    return p;
  };
  double sm = 0.0;
  for (int j = 0; j < T; ++j)
    for (int i = 0; i < n; ++i) sm += mass(j, i);
  auto hblock = [&](int j, int i) { return h_.data() + 3 * (static_cast<size_t>(j) * n + i); };
  flock(L, v, q2);
  double num, den;
  linearise(L, v, q2, num, den);
  if (!(den > 0.0)) den = 1.0;
  double rel = num == 0.0 ? 0.0 : std::sqrt(num / den);
  ControlResult out;
  bool deflated = true;
  std::vector<double*> dp = ptrs(d_), tp = ptrs(trial_);
  while (rel > tol && out.iterations < max_iterations) {
    // The right-hand side H r and the coarse matrix E = <H - s2>.
    double e[3] = {0.0, 0.0, 0.0};
    for (int j = 0; j < T; ++j)
      for (int i = 0; i < n; ++i) {
        const double* h = hblock(j, i);
        const size_t o = j * per + i;
        double r[2] = {u_[o] - v[j][i], dims == 2 ? u_[o + n] - v[j][n + i] : 0.0}, hr[2];
        block_apply(dims, h, r, hr);
        for (int d = 0; d < dims; ++d) r_[o + static_cast<size_t>(d) * n] = hr[d];
        const double s2 = L[j].s2[i];
        e[0] += mass(j, i) * (h[0] - s2);
        e[1] += mass(j, i) * h[1];
        e[2] += mass(j, i) * (h[2] - s2);
      }
    const bool deflate = positive(dims, e);
    deflated = deflate;
    // E^-1 <(H - s2) a>, the constants' part of a.
    auto coarse = [&](const std::vector<double>& a, double* mu) {
      double s[2] = {0.0, 0.0};
      for (int j = 0; j < T; ++j)
        for (int i = 0; i < n; ++i) {
          const double* h = hblock(j, i);
          const double s2 = L[j].s2[i];
          const double hm[3] = {h[0] - s2, h[1], h[2] - s2};
          const size_t o = j * per + i;
          double ai[2] = {a[o], dims == 2 ? a[o + n] : 0.0}, y[2];
          block_apply(dims, hm, ai, y);
          for (int d = 0; d < dims; ++d) s[d] += mass(j, i) * y[d];
        }
      block_solve(dims, e, s, mu);
    };
    auto project = [&] {  // E singular (no energy term): the residual's consistent part
      if (deflate || !(sm > 0.0)) return;
      for (int d = 0; d < dims; ++d) {
        double s = 0.0;
        for (int j = 0; j < T; ++j)
          for (int i = 0; i < n; ++i)
            s += mass(j, i) * r_[j * per + static_cast<size_t>(d) * n + i];
        for (int j = 0; j < T; ++j)
          for (int i = 0; i < n; ++i) r_[j * per + static_cast<size_t>(d) * n + i] -= s / sm;
      }
    };
    std::fill(x_.begin(), x_.end(), 0.0);
    project();
    if (deflate) {  // exact on the constants: E c = <r>
      double s[2] = {0.0, 0.0}, c[2] = {0.0, 0.0};
      for (int j = 0; j < T; ++j)
        for (int d = 0; d < dims; ++d)
          for (int i = 0; i < n; ++i)
            s[d] += mass(j, i) * r_[j * per + static_cast<size_t>(d) * n + i];
      block_solve(dims, e, s, c);
      for (int j = 0; j < T; ++j)
        for (int i = 0; i < n; ++i) {
          const double* h = hblock(j, i);
          const double s2 = L[j].s2[i];
          const double hm[3] = {h[0] - s2, h[1], h[2] - s2};
          double y[2];
          block_apply(dims, hm, c, y);
          for (int d = 0; d < dims; ++d) {
            const size_t o = j * per + static_cast<size_t>(d) * n + i;
            x_[o] = c[d];
            r_[o] -= y[d];
          }
        }
    }
    auto precondition = [&] {
      for (int j = 0; j < T; ++j)
        for (int i = 0; i < n; ++i) {
          const size_t o = j * per + i;
          double ri[2] = {r_[o], dims == 2 ? r_[o + n] : 0.0}, zi[2];
          block_solve(dims, hblock(j, i), ri, zi);
          for (int d = 0; d < dims; ++d) z_[o + static_cast<size_t>(d) * n] = zi[d];
        }
    };
    precondition();
    double rz = dot(r_, z_);
    const double rz0 = rz, eta = std::min(0.1, rel);  // inexact Newton
    double mu[2] = {0.0, 0.0};
    if (deflate) coarse(z_, mu);
    for (int j = 0; j < T; ++j)
      for (int d = 0; d < dims; ++d)
        for (int i = 0; i < n; ++i) {
          const size_t o = j * per + static_cast<size_t>(d) * n + i;
          d_[o] = z_[o] - mu[d];
        }
    while (rz > eta * eta * rz0 && out.iterations < max_iterations) {
      flock(L, dp.data(), qtrial_.data());  // 2 w_f K^-1 * (sum m d), shared by the types
      for (int j = 0; j < T; ++j)
        for (int i = 0; i < n; ++i) {
          const size_t o = j * per + i;
          double di[2] = {d_[o], dims == 2 ? d_[o + n] : 0.0}, hd[2];
          block_apply(dims, hblock(j, i), di, hd);
          for (int d = 0; d < dims; ++d)
            ad_[o + static_cast<size_t>(d) * n] = hd[d] - qtrial_[static_cast<size_t>(d) * n + i];
        }
      const double dad = dot(d_, ad_);
      ++out.iterations;
      if (!(dad > 0.0)) break;  // no descent direction left (an indefinite operator)
      const double alpha = rz / dad;
      for (size_t q = 0; q < nd; ++q) {
        x_[q] += alpha * d_[q];
        r_[q] -= alpha * ad_[q];
      }
      project();
      precondition();
      const double rz_new = dot(r_, z_);
      const double beta = rz_new / rz;
      rz = rz_new;
      if (deflate) coarse(z_, mu);
      for (int j = 0; j < T; ++j)
        for (int d = 0; d < dims; ++d)
          for (int i = 0; i < n; ++i) {
            const size_t o = j * per + static_cast<size_t>(d) * n + i;
            d_[o] = z_[o] + beta * d_[o] - mu[d];
          }
    }
    // The damped step: halve until the residual falls.
    bool accepted = false;
    for (double lambda = 1.0; lambda > 1e-6; lambda *= 0.5) {
      for (int j = 0; j < T; ++j)
        for (size_t q = 0; q < per; ++q) trial_[j * per + q] = v[j][q] + lambda * x_[j * per + q];
      flock(L, tp.data(), qtrial_.data());
      double tn, td;
      linearise(L, tp.data(), qtrial_.data(), tn, td);
      const double trel = tn == 0.0 ? 0.0 : std::sqrt(tn / (td > 0.0 ? td : 1.0));
      if (trel < rel) {
        for (int j = 0; j < T; ++j) std::copy(tp[j], tp[j] + per, v[j]);
        std::copy(qtrial_.begin(), qtrial_.end(), q2);
        rel = trel;
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      flock(L, v, q2);  // restore u_ and h_ at v for the caller's residual
      linearise(L, v, q2, num, den);
      break;
    }
  }
  if (!deflated && sm > 0.0) {  // no energy term: the member with <v> = 0
    for (int d = 0; d < dims; ++d) {
      double s = 0.0;
      for (int j = 0; j < T; ++j)
        for (int i = 0; i < n; ++i) s += mass(j, i) * v[j][d * n + i];
      for (int j = 0; j < T; ++j)
        for (int i = 0; i < n; ++i) v[j][d * n + i] -= s / sm;
    }
    flock(L, v, q2);
  }
  // Where m = 0 the equation is explicit (q2 does not depend on v there).
  for (int j = 0; j < T; ++j)
    for (int i = 0; i < n; ++i)
      if (!(L[j].m[i] > 0.0)) {
        double ux, uy;
        ham_.minimise(L[j].k[i], L[j].q[i], q2[i] - L[j].p[i],
                      dims == 2 ? q2[n + i] - L[j].p[n + i] : 0.0, ux, uy);
        v[j][i] = ux;
        if (dims == 2) v[j][n + i] = uy;
      }
  out.residual = residual(L, v, q2);
  out.converged = out.residual <= tol;
  return out;
}

}  // namespace mfswarm
