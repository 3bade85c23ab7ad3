#pragma once
// The two transport equations on the line, finite volumes on the cell-centred grid, no-flux walls.
//
// FPK (forward):  m_t + (b m)_x - nu m_xx = 0, b = A + v [m/s], m the cell averages [1/m].
// HJB (backward): -psi_t - nu psi_xx = H(x, psi_x), psi [cost*s], with the completed square
//                 H(x, p) = c + A p - (p - G)^2 / (2 M): c the running cost [cost], M > 0 the
//                 control's quadratic weight [cost*s^2/m^2], G = 2 w_f Q [cost*s/m].
//                 Its minimiser is v*(p) = (G - p) / M, so dH/dp = A + v*: psi is carried back
//                 along the same drift b that carries m forward.
//
// Schemes (mfg.scheme):
//  upwind: first-order donor cell, forward Euler. The FPK step is the exact transpose of the HJB
//          step linearised at the current drift (discrete duality), monotone, and it smears a
//          profile with a numerical diffusion |b| dx (1 - CFL) / 2.
//  muscl:  MC-limited linear reconstruction (FPK) and second-order ENO derivatives (HJB), SSP-RK3.
//  weno5:  WENO5-Z reconstruction (FPK) and WENO5-Z one-sided derivatives (HJB, Jiang & Peng),
//          SSP-RK3. The HJB uses the Godunov Hamiltonian, upwinded along the same drift.
// Every FPK step is in flux form with zero wall fluxes (mass conserved to round-off). Each
// forward-Euler stage scales the outgoing fluxes of a cell so that it cannot give away more than
// it holds (inactive where m is resolved), so m >= 0 after every stage and, by convexity of the
// SSP stages, after every step. Steps are split into substeps so that the CFL number stays below
// max_cfl.
#include <vector>

#include "mfswarm/config/scenario.hpp"

namespace mfswarm {

class FpkStepper {
 public:
  FpkStepper(FpkScheme scheme, int n, double dx, double nu);
  // Advances m (n) over dt [s]; the drift (n, cell centres) [m/s] varies linearly from b0 at the
  // start to b1 at the end. Returns the number of substeps used.
  int step(double* m, const double* b0, const double* b1, double dt);
  // One forward-Euler stage out = m + dt L_b m (n each) at a frozen drift b; what step() uses.
  void euler(const double* m, const double* b, double dt, double* out);

  double max_cfl = 0.9;  // |b| dt/dx + 2 nu dt/dx^2 per substep [-]

 private:
  FpkScheme scheme_;
  int n_;
  double dx_, nu_;
  std::vector<double> pad_;      // m with 3 mirrored ghosts per side (n + 6)
  std::vector<double> flux_;     // face fluxes, face f between cells f-1 and f (n + 1) [1/s]
  std::vector<double> keep_;     // outflow scaling per cell (n) [-]
  std::vector<double> lo_, hi_;  // reconstructed values at a cell's left and right faces (n)
  std::vector<double> b_, u1_, u2_, u3_;  // drift at a stage time, stage states (n)
};

// Hamiltonian data at one time level (n values each, cell centres).
struct HamiltonianLevel {
  const double* c = nullptr;  // running cost [cost]
  const double* M = nullptr;  // control weight a_m w_e / Rbar + 2 w_f S [cost*s^2/m^2], > 0
  const double* G = nullptr;  // 2 w_f Q [cost*s/m]
};

class HjbStepper {
 public:
  HjbStepper(FpkScheme scheme, int n, double dx, double nu, double wind);
  // psi (n) at t + dt -> psi at t. `late` holds the coefficients at t + dt, `early` at t; they are
  // interpolated linearly in between. If p_late is given it receives gradient(psi, late) of the
  // incoming psi (a by-product of the first stage). Returns the number of substeps used.
  int step(double* psi, const HamiltonianLevel& late, const HamiltonianLevel& early, double dt,
           double* p_late = nullptr);
  // The gradient the Godunov Hamiltonian selects at each cell (n): the p of the optimal feedback
  // v* = (G - p) / M that the step used.
  void gradient(const double* psi, const HamiltonianLevel& at, double* p);

  double max_cfl = 0.9;

 private:
  // out = psi + dt (nu psi_xx + H_Godunov); when p != nullptr also stores the selected gradient.
  void euler(const double* psi, const double* c, const double* M, const double* G, double dt,
             double* out, double* p);
  FpkScheme scheme_;
  int n_;
  double dx_, nu_, wind_;
  std::vector<double> pad_, diff_;    // psi with 3 ghosts (n + 6), differences (n + 5)
  std::vector<double> c_, M_, G_;     // coefficients at a stage time (n)
  std::vector<double> u1_, u2_, u3_;  // stage states (n)
  std::vector<double> pm_, pp_;       // one-sided derivatives p-, p+ (n + 1)
};

}  // namespace mfswarm
