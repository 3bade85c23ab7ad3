#pragma once
// The two transport equations on the line or the plane, finite volumes on the cell-centred grid,
// no-flux walls.
//
// FPK (forward):  m_t + div(b m) - nu Lap m = 0, b = A + v [m/s], m the cell averages [1/m^dims].
// HJB (backward): -psi_t - nu Lap psi = H(z, grad psi), psi [cost*s], with
//                 H(z, p) = c + A.p + h(|G - p|) from the Hamiltonian seam (airframe/
//                 hamiltonian.hpp): c the running cost [cost], M the control's quadratic weight
//                 [cost*s^2/m^2], G = 2 w_f Q [cost*s/m], k the energy weight [cost/W]. The closed
//                 form (Proposition 1) is the completed square c + A.p - |p - G|^2 / (2 M) with
//                 minimiser v*(p) = (G - p) / M. Either way dH/dp = A + v*: psi is carried back
//                 along the same drift b that carries m forward.
//
// The plane is done dimension by dimension: the FPK's face fluxes are the line's along every
// row and every column. The closed form's H separates into a sum over the axes of concave
// functions of p_x and p_y (plus c), so its Godunov Hamiltonian is the sum of the axes' 1-D
// Godunov terms. An airframe's H depends on |G - p| and does not separate: the plane takes the
// local Lax–Friedrichs Hamiltonian H(p_mid) + sum_a alpha_a (p_a+ - p_a-) / 2 with alpha_a >=
// |A_a + v*| over the cell's box of one-sided gradients (monotone); under `upwind` alpha_a =
// |A_a| + V_cap, and the FPK's donor cell becomes the Rusanov flux with the same alpha, the exact
// transpose again. On the line every Hamiltonian takes Godunov's flux. Plane
// fields are row-major over (x, y), cell (i, j) at i * ny + j; a vector field (drift, G, the
// gradient) stores its x component for all cells, then its y component. Lines are independent,
// so they are split over the Workers' threads with results independent of the thread count.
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

#include "mfswarm/airframe/hamiltonian.hpp"
#include "mfswarm/config/scenario.hpp"

namespace mfswarm {

class Workers;

// Plane: columns (x lines, stride ny in memory) are gathered this many at a time, a cache line of
// every row [-].
inline constexpr int kColumnBatch = 8;

class FpkStepper {
 public:
  FpkStepper(FpkScheme scheme, int n, double dx, double nu)
      : FpkStepper(scheme, n, 1, dx, dx, nu) {}
  // The plane when ny > 1 (nx x ny cells of dx x dy [m]).
  FpkStepper(FpkScheme scheme, int nx, int ny, double dx, double dy, double nu);
  // Lines run on these threads (nullptr: on the caller); one Line scratch per thread.
  void set_workers(Workers* w);
  // Advances m (n) over dt [s]; the drift (dims x n, cell centres) [m/s] varies linearly from b0
  // at the start to b1 at the end. Returns the number of substeps used.
  int step(double* m, const double* b0, const double* b1, double dt);
  // One forward-Euler stage out = m + dt L_b m (n each) at a frozen drift b; what step() uses.
  void euler(const double* m, const double* b, double dt, double* out);
  // `upwind` only: the Rusanov flux (b_(k-1) + alpha) m_(k-1) / 2 + (b_k - alpha) m_k / 2 with
  // these speeds per axis [m/s] instead of the donor cell, the transpose of the HJB's global
  // Lax–Friedrichs flux (alpha >= |b| everywhere). 0 (the default): the donor cell.
  void set_rusanov(double alpha_x, double alpha_y);

  double max_cfl = 0.9;  // sum over axes of |b| dt/dx + 2 nu dt/dx^2 per substep [-]

 private:
  struct Line {                  // one thread's scratch for one line of at most L cells
    std::vector<double> m, b;    // density and drift of kColumnBatch columns, gathered (8 L)
    std::vector<double> pad;     // m with 3 mirrored ghosts per side (L + 6)
    std::vector<double> lo, hi;  // reconstructed values at a cell's left and right faces (L)
    std::vector<double> f;       // face fluxes of kColumnBatch gathered columns (8 (L + 1))
    double drift_x = 0.0, drift_y = 0.0;  // this thread's largest |b| per axis [m/s]
    double peak = 0.0;                    // this thread's largest m [1/m^dims]
  };
  // Face fluxes f (n + 1) of one contiguous line of n cells of width h, walls f_0 = f_n = 0;
  // alpha is the axis' Rusanov speed (set_rusanov).
  void line_fluxes(const double* m, const double* b, int n, double h, double alpha, double* f,
                   Line& s) const;
  // The plane's stage in three passes over the grid (euler()): the x faces of columns [j0, j1);
  // the y faces and the outflow scaling of rows [i0, i1); the update of rows [i0, i1).
  void x_faces(const double* m, const double* b, int j0, int j1, Line& s);
  void y_faces(const double* m, const double* b, double rx, double ry, int i0, int i1, Line& s);
  void update(const double* m, double rx, double ry, int i0, int i1, double* out);
  FpkScheme scheme_;
  int nx_, ny_, dims_;
  double dx_, dy_, nu_;
  double rusanov_[2] = {0.0, 0.0};  // alpha per axis [m/s]; 0: donor cell
  Workers* workers_ = nullptr;
  std::vector<Line> lines_;
  std::vector<double> fx_;    // x-face fluxes, face k of column j at k ny + j ((nx + 1) ny) [1/s]
  std::vector<double> fy_;    // y-face fluxes, row i's faces at i (ny + 1) (plane only)
  std::vector<double> keep_;  // outflow scaling per cell (n) [-]
  std::vector<double> b_, u1_, u2_, u3_;  // drift at a stage time (dims n), stage states (n)
};

// Hamiltonian data at one time level (cell centres).
struct HamiltonianLevel {
  const double* c = nullptr;  // running cost [cost] (n)
  const double* M = nullptr;  // quadratic weight a + 2 w_f S [cost*s^2/m^2], > 0 (n); a is the
                              // closed form's energy weight a_m w_e / Rbar, 0 for an airframe
  const double* G = nullptr;  // 2 w_f Q [cost*s/m] (dims x n)
  const double* k = nullptr;  // an airframe's energy weight w_e / Rbar [cost/W] (n); unused by
                              // the closed form
};

class HjbStepper {
 public:
  HjbStepper(FpkScheme scheme, int n, double dx, double nu, double wind)
      : HjbStepper(scheme, n, 1, dx, dx, nu, wind, 0.0) {}
  // The plane when ny > 1, mean wind (wind_x, wind_y) [m/s].
  HjbStepper(FpkScheme scheme, int nx, int ny, double dx, double dy, double nu, double wind_x,
             double wind_y);
  void set_workers(Workers* w);
  // The Hamiltonian (outlives the stepper); nullptr, the default, is Proposition 1's closed form.
  void set_hamiltonian(const Hamiltonian* h);
  // psi (n) at t + dt -> psi at t. `late` holds the coefficients at t + dt, `early` at t; they are
  // interpolated linearly in between. If p_late is given it receives gradient(psi, late) of the
  // incoming psi (a by-product of the first stage). Returns the number of substeps used.
  int step(double* psi, const HamiltonianLevel& late, const HamiltonianLevel& early, double dt,
           double* p_late = nullptr);
  // The gradient the Godunov Hamiltonian selects at each cell (dims x n): the p of the optimal
  // feedback v* = (G - p) / M that the step used.
  void gradient(const double* psi, const HamiltonianLevel& at, double* p);

  double max_cfl = 0.9;

 private:
  struct Line {  // one thread's scratch for one line of at most L cells
    std::vector<double> psi, c, M, G, k, acc, p;  // gathered inputs and outputs (kColumnBatch L)
    std::vector<double> pad, diff;                // psi with 3 ghosts (L + 6), differences (L + 5)
    std::vector<double> pm, pp;                   // one-sided derivatives p-, p+ (L + 1)
    std::vector<double> pm2, pp2, lap2;   // the plane's airframe flux: x-pass values per cell (L)
    double drift_x = 0.0, drift_y = 0.0;  // this thread's largest |b| per axis [m/s]
  };
  // The one-sided derivatives of a line of n cells of width h into s.pm, s.pp (aligned: cell i's
  // p- at pm[i], its p+ at pp[i + shift()]) and the differences s.diff.
  void derivatives(const double* psi, int n, double h, Line& s) const;
  int shift() const;
  // Along one contiguous line of n cells of width h with wind A: acc_i = nu psi'' - H_i, H_i the
  // axis' Godunov term (with -c when c != nullptr), and the selected gradient p (if wanted).
  void line(const double* psi, const double* c, const double* M, const double* G, const double* k,
            double A, int n, double h, double* acc, double* p, Line& s) const;
  // out = psi + dt (nu Lap psi + H_numerical); when p != nullptr also the selected gradient.
  void euler(const HamiltonianLevel& at, const double* psi, double dt, double* out, double* p);
  // The plane's stage in two passes (euler()): acc_ (and p) along columns [j0, j1) with the
  // running cost; then along rows [i0, i1), and out. An airframe's flux keeps the x pass's
  // derivatives per cell and combines both axes in the row pass.
  void x_lines(const HamiltonianLevel& at, const double* psi, int j0, int j1, double* p, Line& s);
  void y_lines(const HamiltonianLevel& at, const double* psi, double dt, int i0, int i1,
               double* out, double* p, Line& s);
  // The airframe's local Lax–Friedrichs flux of row i from the x pass's derivatives (xm_, xp_,
  // xl_) and the row's own (in s): out and p for the row.
  void lax_friedrichs_row(const HamiltonianLevel& at, const double* psi, double dt, int i,
                          double* out, double* p, Line& s) const;
  // The largest |wind + v*| per axis over rows [i0, i1) of both levels, into s (step()'s CFL).
  void drift_bounds(const double* psi, const HamiltonianLevel& late, const HamiltonianLevel& early,
                    int i0, int i1, Line& s) const;
  FpkScheme scheme_;
  int nx_, ny_, dims_;
  double dx_, dy_, nu_, wind_x_, wind_y_;
  Workers* workers_ = nullptr;
  std::vector<Line> lines_;
  const Hamiltonian* ham_ = nullptr;  // nullptr: the closed form
  HoldSpeed hold_;                    // the curve at the hold speed |wind_x| (the line's Godunov)
  // An airframe's last V* per cell, the next minimisation's starting guess (n; the plane also
  // the Lax–Friedrichs speed's). Each cell is evaluated by one thread in a fixed order, so the
  // guesses, and the results, do not depend on the thread count.
  mutable std::vector<double> guess_, guess_hat_;
  std::vector<double> acc_;           // nu Lap psi - H (n)
  std::vector<double> xm_, xp_, xl_;  // plane, airframe: p_x-, p_x+, nu psi_xx per cell (n)
  std::vector<double> c_, M_, G_;     // coefficients at a stage time (n, n, dims n)
  std::vector<double> u1_, u2_, u3_;  // stage states (n)
};

}  // namespace mfswarm
