#pragma once
// The equilibrium control at one time level when the Hamiltonian has no closed form (an
// airframe's power curve, airframe/hamiltonian.hpp): v = u*(G[v] - p) at every cell, with
// G[v] = 2 w_f K^-1 * (m v) component by component and u* the seam's minimiser. The closed form's
// equation is linear and control.hpp solves it; this one is not.
//
// Facts used (<f> = sum over cells of m f, H(u) = grad^2 L(u) the curvature of the running cost
// k Pi(|u|) + q |u|^2 / 2 at u, a dims x dims block per cell: radial k Pi'' + q along u,
// tangential k Pi'/|u| + q across):
//  * Newton's step d for the residual r = u*(G[v] - p) - v solves (H - 2 w_f K_m) d = H r, H at
//    u*: the closed form's operator M - 2 w_f K_m with the block H in place of M. Scaled by m it
//    is symmetric, and <d, (H - 2 w_f K_m) d> = <d (H - q) d> + w_f sum sum m m |d(x) - d(y)|^2 / K,
//    with H - q = k grad^2 Pi >= 0 wherever Pi is convex and rising: conjugate gradients apply.
//  * Constants are its slow mode, (H - 2 w_f K_m) c = (H - q) c, deflated exactly; and at the
//    solution <k grad Pi(|v|)> = -<p> (the level equation summed with the weights m, the flocking
//    terms cancelling by symmetry), which the Jacobi sweep's coarse correction restores.
//  * Where m = 0 the equation is explicit: v = u*(G - p).
//  * Newton's steps are damped by halving until the residual falls; a step that finds no descent
//    (a relaxed control at a jump of u*, where H is singular) ends the solve as not converged.
#include <vector>

#include "mfswarm/airframe/hamiltonian.hpp"
#include "mfswarm/mfg/control.hpp"

namespace mfswarm {

struct CurveLevel {
  const double* m = nullptr;  // density, cell averages (n) [1/m^dims]
  const double* k = nullptr;  // energy weight w_e / (Rbar / rate_unit) (n) [cost/W]
  const double* q = nullptr;  // quadratic weight 2 w_f S (n) [cost*s^2/m^2]
  const double* p = nullptr;  // grad psi (dims n, component-major) [cost/m]
};

class CurveControl {
 public:
  CurveControl(FftConvolution& conv, int kernel, double w_f, const Hamiltonian& h, int dims);

  // One nonlinear Jacobi sweep v <- u*(q2 - p) from q2 = 2 w_f Q[v_old] (given, dims n), then the
  // coarse correction: the constant c for which <k grad Pi(|v + c|)> = -<p> (Newton on c). `warm`
  // (dims n, may be null) is v_old, whose speeds start the minimisations.
  void jacobi(const CurveLevel& L, const double* q2, double* v, const double* warm = nullptr);

  // Damped Newton from the warm start v (dims n), each step by deflated block CG, to relative
  // residual `tol` or `max_iterations` CG iterations in all. On return q2 = 2 w_f Q[v].
  ControlResult solve(const CurveLevel& L, double* v, double* q2, double tol, int max_iterations);

  // Relative residual sqrt(<r H r> / <(|p|^2 + |2 w_f Q|^2) / H_rr>) of r = u*(G[v] - p) - v (H at
  // u*, H_rr its radial curvature), as control.hpp's for the closed form. Fills q2.
  double residual(const CurveLevel& L, const double* v, double* q2);

 private:
  void flock(const CurveLevel& L, const double* v, double* q2);  // q2 = 2 w_f K^-1 * (m v)
  // u = u*(q2 - p) and the curvature blocks there (h: 3 values per cell, xx, xy, yy; the line
  // uses xx); returns the weighted norms of the residual u - v: num = <r H r>, den as residual().
  void linearise(const CurveLevel& L, const double* v, const double* q2, double& num, double& den);
  FftConvolution& conv_;
  int kernel_;
  double w_f_;
  const Hamiltonian& ham_;
  int dims_, n_;
  std::vector<double> u_, h_, r_, z_, d_, ad_, x_, work_, trial_, qtrial_;
};

}  // namespace mfswarm
