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

}  // namespace

CurveControl::CurveControl(FftConvolution& conv, int kernel, double w_f, const Hamiltonian& h,
                           int dims)
    : conv_(conv), kernel_(kernel), w_f_(w_f), ham_(h), dims_(dims), n_(conv.size()) {
  const size_t nd = static_cast<size_t>(dims) * n_;
  for (auto* v : {&u_, &r_, &z_, &d_, &ad_, &x_, &trial_, &qtrial_}) v->assign(nd, 0.0);
  h_.assign(static_cast<size_t>(n_) * 3, 0.0);
  work_.assign(n_, 0.0);
}

void CurveControl::flock(const CurveLevel& L, const double* v, double* q2) {
  for (int d = 0; d < dims_; ++d) {
    const size_t o = static_cast<size_t>(d) * n_;
    for (int i = 0; i < n_; ++i) work_[i] = L.m[i] * v[o + i];
    conv_.apply(kernel_, work_.data(), q2 + o);
    for (int i = 0; i < n_; ++i) q2[o + i] *= 2.0 * w_f_;
  }
}

void CurveControl::linearise(const CurveLevel& L, const double* v, const double* q2, double& num,
                             double& den) {
  const int n = n_;
  num = den = 0.0;
  for (int i = 0; i < n; ++i) {
    const double wx = q2[i] - L.p[i];
    const double wy = dims_ == 2 ? q2[n + i] - L.p[n + i] : 0.0;
    double ux, uy;
    double guess = std::hypot(v[i], dims_ == 2 ? v[n + i] : 0.0);
    ham_.minimise(L.k[i], L.q[i], wx, wy, ux, uy, guess);
    const double speed = std::hypot(ux, uy);
    const Curvature c = ham_.curvature(L.k[i], L.q[i], speed);
    double* h = h_.data() + 3 * static_cast<size_t>(i);
    if (dims_ == 1 || speed == 0.0) {
      h[0] = h[2] = c.radial;
      h[1] = 0.0;
    } else {  // radial along u, tangential across
      const double ex = ux / speed, ey = uy / speed;
      h[0] = c.radial * ex * ex + c.tangential * ey * ey;
      h[1] = (c.radial - c.tangential) * ex * ey;
      h[2] = c.radial * ey * ey + c.tangential * ex * ex;
    }
    u_[i] = ux;
    if (dims_ == 2) u_[n + i] = uy;
    double r[2] = {ux - v[i], dims_ == 2 ? uy - v[n + i] : 0.0}, hr[2];
    block_apply(dims_, h, r, hr);
    double rr = r[0] * hr[0], pq = L.p[i] * L.p[i] + q2[i] * q2[i];
    if (dims_ == 2) {
      rr += r[1] * hr[1];
      pq += L.p[n + i] * L.p[n + i] + q2[n + i] * q2[n + i];
    }
    num += L.m[i] * rr;
    den += L.m[i] * pq / c.radial;
  }
}

double CurveControl::residual(const CurveLevel& L, const double* v, double* q2) {
  flock(L, v, q2);
  double num, den;
  linearise(L, v, q2, num, den);
  return num == 0.0 ? 0.0 : std::sqrt(num / (den > 0.0 ? den : 1.0));
}

void CurveControl::jacobi(const CurveLevel& L, const double* q2, double* v, const double* warm) {
  const int n = n_;
  double sm = 0.0, sk = 0.0, sp[2] = {0.0, 0.0}, smv[2] = {0.0, 0.0};
  for (int i = 0; i < n; ++i) {
    double ux, uy;
    double guess = warm ? std::hypot(warm[i], dims_ == 2 ? warm[n + i] : 0.0) : -1.0;
    ham_.minimise(L.k[i], L.q[i], q2[i] - L.p[i], dims_ == 2 ? q2[n + i] - L.p[n + i] : 0.0, ux,
                  uy, guess);
    v[i] = ux;
    if (dims_ == 2) v[n + i] = uy;
    sm += L.m[i];
    sk += L.m[i] * L.k[i];
    for (int d = 0; d < dims_; ++d) {
      sp[d] += L.m[i] * L.p[d * n + i];
      smv[d] += L.m[i] * v[d * n + i];
    }
  }
  double c[2] = {0.0, 0.0};
  if (!(sk > 0.0)) {  // no energy term (w_e = 0): the least-norm member, <v> = 0
    for (int d = 0; d < dims_; ++d) c[d] = sm > 0.0 ? -smv[d] / sm : 0.0;
  } else {
    // Newton on c for F(c) = <k grad Pi(v + c)> + <p> = 0, with k grad Pi(u) = (H_t - q) u and its
    // Jacobian <H - q>; a non-positive Jacobian (a relaxed control) keeps c = 0. One step: the
    // curve is close to quadratic over the small c a sweep needs, and the fixed point iterates.
    for (int it = 0; it < 1; ++it) {
      double f[2] = {sp[0], sp[1]}, e[3] = {0.0, 0.0, 0.0};
      for (int i = 0; i < n; ++i) {
        const double ux = v[i] + c[0], uy = dims_ == 2 ? v[n + i] + c[1] : 0.0;
        const double speed = std::hypot(ux, uy);
        const Curvature cu = ham_.curvature(L.k[i], L.q[i], speed);
        const double t = cu.tangential - L.q[i], r = cu.radial - L.q[i];
        f[0] += L.m[i] * t * ux;
        if (dims_ == 2) f[1] += L.m[i] * t * uy;
        if (dims_ == 1 || speed == 0.0) {
          e[0] += L.m[i] * r;
          e[2] += L.m[i] * r;
        } else {
          const double ex = ux / speed, ey = uy / speed;
          e[0] += L.m[i] * (r * ex * ex + t * ey * ey);
          e[1] += L.m[i] * (r - t) * ex * ey;
          e[2] += L.m[i] * (r * ey * ey + t * ex * ex);
        }
      }
      if (!positive(dims_, e)) break;
      double step[2] = {0.0, 0.0};
      block_solve(dims_, e, f, step);
      c[0] -= step[0];
      if (dims_ == 2) c[1] -= step[1];
      if (std::hypot(step[0], step[1]) <= 1e-15 * (1.0 + std::hypot(c[0], c[1]))) break;
    }
  }
  for (int d = 0; d < dims_; ++d)
    for (int i = 0; i < n; ++i) v[d * n + i] += c[d];
}

ControlResult CurveControl::solve(const CurveLevel& L, double* v, double* q2, double tol,
                                  int max_iterations) {
  const int n = n_, dims = dims_;
  const size_t nd = static_cast<size_t>(dims) * n;
  const double* m = L.m;
  auto dot = [&](const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0.0;
    for (int d = 0; d < dims; ++d)
      for (int i = 0; i < n; ++i) s += m[i] * a[d * n + i] * b[d * n + i];
    return s;
  };
  double sm = 0.0;
  for (int i = 0; i < n; ++i) sm += m[i];
  flock(L, v, q2);
  double num, den;
  linearise(L, v, q2, num, den);
  if (!(den > 0.0)) den = 1.0;
  double rel = num == 0.0 ? 0.0 : std::sqrt(num / den);
  ControlResult out;
  bool deflated = true;
  while (rel > tol && out.iterations < max_iterations) {
    // The right-hand side H r and the coarse matrix E = <H - q>.
    double e[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < n; ++i) {
      const double* h = h_.data() + 3 * static_cast<size_t>(i);
      double r[2] = {u_[i] - v[i], dims == 2 ? u_[n + i] - v[n + i] : 0.0}, hr[2];
      block_apply(dims, h, r, hr);
      for (int d = 0; d < dims; ++d) r_[d * n + i] = hr[d];
      e[0] += m[i] * (h[0] - L.q[i]);
      e[1] += m[i] * h[1];
      e[2] += m[i] * (h[2] - L.q[i]);
    }
    const bool deflate = positive(dims, e);
    deflated = deflate;
    // The constants' part: exactly (deflate), or the consistent part only (E singular).
    auto coarse = [&](const std::vector<double>& a, double* mu) {  // E^-1 <(H - q) a>
      double s[2] = {0.0, 0.0};
      for (int i = 0; i < n; ++i) {
        const double* h = h_.data() + 3 * static_cast<size_t>(i);
        const double hm[3] = {h[0] - L.q[i], h[1], h[2] - L.q[i]};
        double ai[2] = {a[i], dims == 2 ? a[n + i] : 0.0}, y[2];
        block_apply(dims, hm, ai, y);
        for (int d = 0; d < dims; ++d) s[d] += m[i] * y[d];
      }
      block_solve(dims, e, s, mu);
    };
    auto project = [&] {
      if (deflate || !(sm > 0.0)) return;
      for (int d = 0; d < dims; ++d) {
        double s = 0.0;
        for (int i = 0; i < n; ++i) s += m[i] * r_[d * n + i];
        for (int i = 0; i < n; ++i) r_[d * n + i] -= s / sm;
      }
    };
    std::fill(x_.begin(), x_.end(), 0.0);
    project();
    if (deflate) {  // exact on the constants: E c = <r>
      double s[2] = {0.0, 0.0}, c[2] = {0.0, 0.0};
      for (int d = 0; d < dims; ++d)
        for (int i = 0; i < n; ++i) s[d] += m[i] * r_[d * n + i];
      block_solve(dims, e, s, c);
      for (int i = 0; i < n; ++i) {
        const double* h = h_.data() + 3 * static_cast<size_t>(i);
        const double hm[3] = {h[0] - L.q[i], h[1], h[2] - L.q[i]};
        double y[2];
        block_apply(dims, hm, c, y);
        for (int d = 0; d < dims; ++d) {
          x_[d * n + i] = c[d];
          r_[d * n + i] -= y[d];
        }
      }
    }
    auto precondition = [&] {
      for (int i = 0; i < n; ++i) {
        double ri[2] = {r_[i], dims == 2 ? r_[n + i] : 0.0}, zi[2];
        block_solve(dims, h_.data() + 3 * static_cast<size_t>(i), ri, zi);
        for (int d = 0; d < dims; ++d) z_[d * n + i] = zi[d];
      }
    };
    precondition();
    double rz = dot(r_, z_);
    const double rz0 = rz, eta = std::min(0.1, rel);  // inexact Newton
    double mu[2] = {0.0, 0.0};
    if (deflate) coarse(z_, mu);
    for (int d = 0; d < dims; ++d)
      for (int i = 0; i < n; ++i) d_[d * n + i] = z_[d * n + i] - mu[d];
    while (rz > eta * eta * rz0 && out.iterations < max_iterations) {
      flock(L, d_.data(), ad_.data());  // 2 w_f K^-1 * (m d)
      for (int i = 0; i < n; ++i) {
        double di[2] = {d_[i], dims == 2 ? d_[n + i] : 0.0}, hd[2];
        block_apply(dims, h_.data() + 3 * static_cast<size_t>(i), di, hd);
        for (int d = 0; d < dims; ++d) ad_[d * n + i] = hd[d] - ad_[d * n + i];
      }
      const double dad = dot(d_, ad_);
      ++out.iterations;
      if (!(dad > 0.0)) break;  // no descent direction left (an indefinite operator)
      const double alpha = rz / dad;
      for (size_t j = 0; j < nd; ++j) {
        x_[j] += alpha * d_[j];
        r_[j] -= alpha * ad_[j];
      }
      project();
      precondition();
      const double rz_new = dot(r_, z_);
      const double beta = rz_new / rz;
      rz = rz_new;
      if (deflate) coarse(z_, mu);
      for (int d = 0; d < dims; ++d)
        for (int i = 0; i < n; ++i) d_[d * n + i] = z_[d * n + i] + beta * d_[d * n + i] - mu[d];
    }
    // The damped step: halve until the residual falls.
    bool accepted = false;
    for (double lambda = 1.0; lambda > 1e-6; lambda *= 0.5) {
      for (size_t j = 0; j < nd; ++j) trial_[j] = v[j] + lambda * x_[j];
      flock(L, trial_.data(), qtrial_.data());
      double tn, td;
      linearise(L, trial_.data(), qtrial_.data(), tn, td);
      const double trel = tn == 0.0 ? 0.0 : std::sqrt(tn / (td > 0.0 ? td : 1.0));
      if (trel < rel) {
        std::copy(trial_.begin(), trial_.end(), v);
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
      for (int i = 0; i < n; ++i) s += m[i] * v[d * n + i];
      for (int i = 0; i < n; ++i) v[d * n + i] -= s / sm;
    }
    flock(L, v, q2);
  }
  // Where m = 0 the equation is explicit (q2 does not depend on v there).
  for (int i = 0; i < n; ++i)
    if (!(m[i] > 0.0)) {
      double ux, uy;
      ham_.minimise(L.k[i], L.q[i], q2[i] - L.p[i], dims == 2 ? q2[n + i] - L.p[n + i] : 0.0, ux,
                    uy);
      v[i] = ux;
      if (dims == 2) v[n + i] = uy;
    }
  out.residual = residual(L, v, q2);
  out.converged = out.residual <= tol;
  return out;
}

}  // namespace mfswarm
