#pragma once
// The equilibrium control at one time level (Proposition 1 with v-bar = v*):
//   (M - 2 w_f K_m) v = -p,   M = a + 2 w_f S,   (K_m v)(x) = int m(y) v(y) / K(x - y) dy,
// with a = a_m w_e / (Rbar / rate_unit), S = K^-1 * m and p = psi_x. Equivalently
// v = (2 w_f Q[v] - p) / M with Q = K^-1 * (m v).
//
// Facts used (<f> = int m f):
//  * Scaled by m the operator is symmetric, and <v, A v> = <a v^2> + w_f int int m m
//    (v(x) - v(y))^2 / K >= 0: conjugate gradients apply, with the Jacobi preconditioner m M.
//  * Constants are the slow mode: (M - 2 w_f K_m) 1 = a, so the flocking part annihilates them and
//    <a v> = -<p> holds exactly at the solution. The solver deflates the constant mode with this
//    identity. With w_e = 0 (a = 0) the operator is singular up to constants; the solution with
//    <v> = 0 is the minimum-norm one (in the m-weighted norm).
//  * Where m = 0 the equation is explicit: v = (2 w_f Q - p) / M.
#include "mfswarm/mfg/convolution.hpp"

namespace mfswarm {

struct ControlLevel {
  const double* m = nullptr;   // density, cell averages (n) [1/m]
  const double* a = nullptr;   // energy weight a_m w_e / (Rbar / rate_unit) (n) [cost*s^2/m^2]
  const double* s2 = nullptr;  // 2 w_f S (n) [cost*s^2/m^2]
  const double* p = nullptr;   // psi_x (n) [cost/m]
};

struct ControlResult {
  int iterations = 0;
  double residual = 0.0;  // final relative residual (see ControlSolver::residual)
  bool converged = false;
};

class ControlSolver {
 public:
  // `conv` with kernel `kernel` = the cell weights of 1/K; w_f the flocking weight [-].
  ControlSolver(FftConvolution& conv, int kernel, double w_f);

  // One Jacobi sweep v <- (2 w_f Q[v] - p) / M from q2 = 2 w_f Q[v_old] (given), followed by the
  // coarse (constant-mode) correction that makes <a v> = -<p> hold (or <v> = 0 when a = 0).
  void jacobi(const ControlLevel& L, const double* q2, double* v);

  // Deflated preconditioned CG from the warm start v (n) to relative residual `tol` or
  // `max_iterations`. On return q2 (n) = 2 w_f Q[v].
  ControlResult solve(const ControlLevel& L, double* v, double* q2, double tol, int max_iterations);

  // Relative residual sqrt(<rho^2 / M> / <(p^2 + (2 w_f Q)^2) / M>), rho = -p - M v + 2 w_f Q[v]
  // (absolute when both terms vanish; with a = 0 the part of rho along the constants, which no v
  // can change, is left out). Fills q2.
  double residual(const ControlLevel& L, const double* v, double* q2);

 private:
  void min_norm(const ControlLevel& L, double* v, double* q2);  // v -= <v> / <1>, q2 to match
  FftConvolution& conv_;
  int kernel_;
  double w_f_;
  int n_;
  std::vector<double> rho_, z_, d_, ad_, work_;  // CG vectors (n)
};

}  // namespace mfswarm
