#include "mfswarm/mfg/control.hpp"

#include <cmath>

namespace mfswarm {

ControlSolver::ControlSolver(FftConvolution& conv, int kernel, double w_f)
    : conv_(conv),
      kernel_(kernel),
      w_f_(w_f),
      n_(conv.size()),
      rho_(n_),
      z_(n_),
      d_(n_),
      ad_(n_),
      work_(n_) {}

void ControlSolver::jacobi(const ControlLevel& L, const double* q2, double* v) {
  double sa = 0.0, sp = 0.0, sav = 0.0, sm = 0.0, smv = 0.0;
  for (int i = 0; i < n_; ++i) {
    v[i] = (q2[i] - L.p[i]) / (L.a[i] + L.s2[i]);
    sa += L.m[i] * L.a[i];
    sp += L.m[i] * L.p[i];
    sav += L.m[i] * L.a[i] * v[i];
    sm += L.m[i];
    smv += L.m[i] * v[i];
  }
  // Constant-mode correction: exact for the mode that Jacobi damps by only 2 w_f S / M ~ 1.
  const double c = sa > 0.0 ? (-sp - sav) / sa : (sm > 0.0 ? -smv / sm : 0.0);
  for (int i = 0; i < n_; ++i) v[i] += c;
}

double ControlSolver::residual(const ControlLevel& L, const double* v, double* q2) {
  for (int i = 0; i < n_; ++i) work_[i] = L.m[i] * v[i];
  conv_.apply(kernel_, work_.data(), q2);
  double sa = 0.0, sm = 0.0, sr = 0.0;
  for (int i = 0; i < n_; ++i) {
    q2[i] *= 2.0 * w_f_;
    rho_[i] = -L.p[i] - (L.a[i] + L.s2[i]) * v[i] + q2[i];
    sa += L.m[i] * L.a[i];
    sm += L.m[i];
    sr += L.m[i] * rho_[i];
  }
  // With a = 0 only the part of rho orthogonal to the constants can vanish (the rest is the
  // rounding of the convolution's symmetry, or an inconsistent p).
  const double shift = sa > 0.0 || !(sm > 0.0) ? 0.0 : sr / sm;
  double num = 0.0, den = 0.0;
  for (int i = 0; i < n_; ++i) {
    const double M = L.a[i] + L.s2[i];
    const double r = rho_[i] - shift;
    num += L.m[i] * r * r / M;
    den += L.m[i] * (L.p[i] * L.p[i] + q2[i] * q2[i]) / M;
  }
  // Relative to the terms that balance M v; absolute when both vanish (then v = 0).
  return num == 0.0 ? 0.0 : std::sqrt(num / (den > 0.0 ? den : 1.0));
}

void ControlSolver::min_norm(const ControlLevel& L, double* v, double* q2) {
  // Shifting v by a constant c moves 2 w_f Q by 2 w_f S c and leaves the residual unchanged.
  double sm = 0.0, smv = 0.0;
  for (int i = 0; i < n_; ++i) {
    sm += L.m[i];
    smv += L.m[i] * v[i];
  }
  if (!(sm > 0.0)) return;
  const double c = -smv / sm;
  for (int i = 0; i < n_; ++i) {
    v[i] += c;
    q2[i] += L.s2[i] * c;
  }
}

ControlResult ControlSolver::solve(const ControlLevel& L, double* v, double* q2, double tol,
                                   int max_iterations) {
  const int n = n_;
  const double* m = L.m;
  double sa = 0.0, sm = 0.0;
  for (int i = 0; i < n; ++i) {
    sa += m[i] * L.a[i];
    sm += m[i];
  }
  const bool deflate = sa > 0.0;
  // Weighted residual r = m rho, rho = -p - M v + q2; preconditioned z = rho / M.
  for (int i = 0; i < n; ++i) work_[i] = m[i] * v[i];
  conv_.apply(kernel_, work_.data(), q2);
  for (int i = 0; i < n; ++i) {
    q2[i] *= 2.0 * w_f_;
    rho_[i] = -L.p[i] - (L.a[i] + L.s2[i]) * v[i] + q2[i];
  }
  // a = 0: A is singular on the constants; CG runs on the consistent part of the residual, from
  // the minimum-norm member of the warm start's class.
  if (!deflate) min_norm(L, v, q2);
  auto project = [&] {
    if (deflate || !(sm > 0.0)) return;
    double sr = 0.0;
    for (int i = 0; i < n; ++i) sr += m[i] * rho_[i];
    for (int i = 0; i < n; ++i) rho_[i] -= sr / sm;
  };
  project();
  if (deflate) {  // exact solve on the constants: Z^T A Z = <a>, Z^T r = <rho>
    double sr = 0.0;
    for (int i = 0; i < n; ++i) sr += m[i] * rho_[i];
    const double c = sr / sa;
    for (int i = 0; i < n; ++i) {
      v[i] += c;
      rho_[i] -= L.a[i] * c;
      q2[i] += L.s2[i] * c;
    }
  }
  double den = 0.0, rz = 0.0, saz = 0.0;
  for (int i = 0; i < n; ++i) {
    const double M = L.a[i] + L.s2[i];
    den += m[i] * (L.p[i] * L.p[i] + q2[i] * q2[i]) / M;
    z_[i] = rho_[i] / M;
    rz += m[i] * rho_[i] * z_[i];
    saz += m[i] * L.a[i] * z_[i];
  }
  const double mu0 = deflate ? saz / sa : 0.0;  // Z^T A z / Z^T A Z, by <a z> = 1^T A z
  for (int i = 0; i < n; ++i) d_[i] = z_[i] - mu0;
  if (!(den > 0.0)) den = 1.0;
  ControlResult out;
  double rel = rz == 0.0 ? 0.0 : std::sqrt(rz / den);
  while (rel > tol && out.iterations < max_iterations) {
    for (int i = 0; i < n; ++i) work_[i] = m[i] * d_[i];
    conv_.apply(kernel_, work_.data(), ad_.data());  // K^-1 * (m d)
    double dad = 0.0;
    for (int i = 0; i < n; ++i) {
      ad_[i] *= 2.0 * w_f_;
      dad += m[i] * d_[i] * ((L.a[i] + L.s2[i]) * d_[i] - ad_[i]);
    }
    ++out.iterations;
    if (!(dad > 0.0)) break;  // breakdown: the search space is exhausted
    const double alpha = rz / dad;
    for (int i = 0; i < n; ++i) {
      v[i] += alpha * d_[i];
      rho_[i] -= alpha * ((L.a[i] + L.s2[i]) * d_[i] - ad_[i]);
      q2[i] += alpha * ad_[i];
    }
    project();
    double rz_new = 0.0;
    saz = 0.0;
    den = 0.0;
    for (int i = 0; i < n; ++i) {
      const double M = L.a[i] + L.s2[i];
      z_[i] = rho_[i] / M;
      rz_new += m[i] * rho_[i] * z_[i];
      den += m[i] * (L.p[i] * L.p[i] + q2[i] * q2[i]) / M;
      saz += m[i] * L.a[i] * z_[i];
    }
    rel = std::sqrt(rz_new / (den > 0.0 ? den : 1.0));
    const double beta = rz_new / rz;
    rz = rz_new;
    const double mu = deflate ? saz / sa : 0.0;
    for (int i = 0; i < n; ++i) d_[i] = z_[i] + beta * d_[i] - mu;
  }
  if (!deflate) min_norm(L, v, q2);  // w_e = 0: the member with <v> = 0
  // Where m = 0 the equation is explicit (q2 does not depend on v there).
  for (int i = 0; i < n; ++i)
    if (!(m[i] > 0.0)) v[i] = (q2[i] - L.p[i]) / (L.a[i] + L.s2[i]);
  out.residual = residual(L, v, q2);
  out.converged = out.residual <= tol;
  return out;
}

}  // namespace mfswarm
