#pragma once
// The equilibrium control at one time level when the level equation is not the closed form's
// linear one for a single population: an airframe's power curve (airframe/hamiltonian.hpp), or
// several user types (docs/model.md section 6, "Types") coupled through Q. For every type j and
// cell,
//   v_j = u*_j(G[v] - p_j),   G[v] = 2 w_f K^-1 * (sum_i m_i v_i) component by component,
// with u*_j the seam's minimiser for type j's weights. control.hpp solves the closed form's
// single population.
//
// Facts used (<f> = sum over types j and cells of m_j f_j; H_j(u) = grad^2 L_j(u) the curvature of
// type j's running cost k_j Pi(|u|) + q_j |u|^2 / 2 at u, a dims x dims block per cell: radial
// k Pi'' + q along u, tangential k Pi'/|u| + q across; q_j = a_j + s2, s2 = 2 w_f S):
//  * Newton's step d for the residual r_j = u*_j(G[v] - p_j) - v_j solves
//    (H - 2 w_f K_m) d = H r with (K_m d)_j = K^-1 * (sum_i m_i d_i): the closed form's operator
//    M - 2 w_f K_m with the blocks H_j in place of M. Scaled by m it is symmetric, and
//    <d, (H - 2 w_f K_m) d> = <d (H - s2) d> + w_f sum_ij int int m_i m_j |d_i(x) - d_j(y)|^2 / K,
//    with H - s2 = k grad^2 Pi + a >= 0 wherever Pi is convex and rising: CG applies.
//  * Constants common to all types are its slow mode, (H - 2 w_f K_m) c = (H - s2) c, deflated
//    exactly; and at the solution <grad L(v) - s2 v> = -<p> (the level equation summed with the
//    weights m, the flocking terms cancelling by symmetry), which the Jacobi sweep's coarse
//    correction restores.
//  * Where m_j = 0 the equation is explicit: v_j = u*_j(G - p_j).
//  * Newton's steps are damped by halving until the residual falls; a step that finds no descent
//    (a relaxed control at a jump of u*, where H is singular) ends the solve as not converged.
#include <vector>

#include "mfswarm/airframe/hamiltonian.hpp"
#include "mfswarm/mfg/control.hpp"

namespace mfswarm {

// One type's level.
struct CurveLevel {
  const double* m = nullptr;   // density, cell averages (n) [1/m^dims]
  const double* k = nullptr;   // energy weight of the curve (n) [cost/W]
  const double* q = nullptr;   // quadratic weight a + 2 w_f S (n) [cost*s^2/m^2]
  const double* s2 = nullptr;  // its flocking part 2 w_f S (n) [cost*s^2/m^2]
  const double* p = nullptr;   // grad psi (dims n, component-major) [cost/m]
};

class CurveControl {
 public:
  CurveControl(FftConvolution& conv, int kernel, double w_f, const Hamiltonian& h, int dims,
               int types = 1);

  // One nonlinear Jacobi sweep v_j <- u*_j(q2 - p_j) from q2 = 2 w_f Q[v_old] (given, dims n),
  // then the coarse correction: the constant c, common to all types, for which
  // <grad L(v + c) - s2 (v + c)> = -<p> (Newton on c). warm[j] (dims n, may be null) is v_old of
  // type j, whose speeds start the minimisations.
  void jacobi(const std::vector<CurveLevel>& L, const double* q2, double* const* v,
              const double* const* warm = nullptr);

  // Damped Newton from the warm start v (types x dims n), each step by deflated block CG, to
  // relative residual `tol` or `max_iterations` CG iterations in all. On return q2 = 2 w_f Q[v].
  ControlResult solve(const std::vector<CurveLevel>& L, double* const* v, double* q2, double tol,
                      int max_iterations);

  // Relative residual sqrt(<r H r> / <(|p|^2 + |2 w_f Q|^2) / H_rr>) of r = u*(G[v] - p) - v (H at
  // u*, H_rr its radial curvature), as control.hpp's for the closed form. Fills q2.
  double residual(const std::vector<CurveLevel>& L, double* const* v, double* q2);

 private:
  // q2 = 2 w_f K^-1 * (sum_j m_j x_j) for x (types x dims n, x[j] each type's).
  void flock(const std::vector<CurveLevel>& L, const double* const* x, double* q2);
  // u = u*(q2 - p) and the curvature blocks there (h_: 3 values per type and cell: xx, xy, yy;
  // the line uses xx); the weighted norms of the residual u - v: num = <r H r>, den as residual().
  void linearise(const std::vector<CurveLevel>& L, const double* const* v, const double* q2,
                 double& num, double& den);
  FftConvolution& conv_;
  int kernel_;
  double w_f_;
  const Hamiltonian& ham_;
  int dims_, n_, types_;
  // Vectors over types x dims x n, type-major.
  std::vector<double> u_, h_, r_, z_, d_, ad_, x_, trial_, work_;
  std::vector<double> qtrial_;  // (dims n)
};

}  // namespace mfswarm
