#pragma once
// The two transport equations on the line or the plane, finite volumes on the cell-centred grid,
// no-flux walls.
//
// FPK (forward):  m_t + div(b m) - nu Lap m = 0, b = A + v [m/s], m the cell averages [1/m^dims].
// HJB (backward): -psi_t - nu Lap psi = H(z, grad psi), psi [cost*s], with the completed square
//                 H(z, p) = c + A.p - |p - G|^2 / (2 M): c the running cost [cost], M > 0 the
//                 control's quadratic weight [cost*s^2/m^2], G = 2 w_f Q [cost*s/m].
//                 Its minimiser is v*(p) = (G - p) / M, so dH/dp = A + v*: psi is carried back
//                 along the same drift b that carries m forward.
//
// The plane is done dimension by dimension: the FPK's face fluxes are the line's along every
// row and every column, and since H separates into a sum over the axes of convex functions of
// p_x and p_y (plus c), its Godunov Hamiltonian is the sum of the axes' 1-D Godunov terms. Plane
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
  // Face fluxes f (n + 1) of one contiguous line of n cells of width h, walls f_0 = f_n = 0.
  void line_fluxes(const double* m, const double* b, int n, double h, double* f, Line& s) const;
  // The plane's stage in three passes over the grid (euler()): the x faces of columns [j0, j1);
  // the y faces and the outflow scaling of rows [i0, i1); the update of rows [i0, i1).
  void x_faces(const double* m, const double* b, int j0, int j1, Line& s);
  void y_faces(const double* m, const double* b, double rx, double ry, int i0, int i1, Line& s);
  void update(const double* m, double rx, double ry, int i0, int i1, double* out);
  FpkScheme scheme_;
  int nx_, ny_, dims_;
  double dx_, dy_, nu_;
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
  const double* M = nullptr;  // control weight a_m w_e / Rbar + 2 w_f S [cost*s^2/m^2], > 0 (n)
  const double* G = nullptr;  // 2 w_f Q [cost*s/m] (dims x n)
};

class HjbStepper {
 public:
  HjbStepper(FpkScheme scheme, int n, double dx, double nu, double wind)
      : HjbStepper(scheme, n, 1, dx, dx, nu, wind, 0.0) {}
  // The plane when ny > 1, mean wind (wind_x, wind_y) [m/s].
  HjbStepper(FpkScheme scheme, int nx, int ny, double dx, double dy, double nu, double wind_x,
             double wind_y);
  void set_workers(Workers* w);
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
    std::vector<double> psi, c, M, G, acc, p;  // gathered inputs and outputs (kColumnBatch L)
    std::vector<double> pad, diff;             // psi with 3 ghosts (L + 6), differences (L + 5)
    std::vector<double> pm, pp;                // one-sided derivatives p-, p+ (L + 1)
    double drift_x = 0.0, drift_y = 0.0;       // this thread's largest |b| per axis [m/s]
  };
  // Along one contiguous line of n cells of width h with wind A: acc_i = nu psi'' - H_i, H_i the
  // axis' Godunov term (with -c when c != nullptr), and the selected gradient p (if wanted).
  void line(const double* psi, const double* c, const double* M, const double* G, double A, int n,
            double h, double* acc, double* p, Line& s) const;
  // out = psi + dt (nu Lap psi + H_Godunov); when p != nullptr also stores the selected gradient.
  void euler(const double* psi, const double* c, const double* M, const double* G, double dt,
             double* out, double* p);
  // The plane's stage in two passes (euler()): acc_ (and p) along columns [j0, j1) with the
  // running cost; then along rows [i0, i1), and out.
  void x_lines(const double* psi, const double* c, const double* M, const double* G, int j0, int j1,
               double* p, Line& s);
  void y_lines(const double* psi, const double* M, const double* G, double dt, int i0, int i1,
               double* out, double* p, Line& s);
  // The largest |wind + v*| per axis over rows [i0, i1) of both levels, into s (step()'s CFL).
  void drift_bounds(const double* psi, const HamiltonianLevel& late, const HamiltonianLevel& early,
                    int i0, int i1, Line& s) const;
  FpkScheme scheme_;
  int nx_, ny_, dims_;
  double dx_, dy_, nu_, wind_x_, wind_y_;
  Workers* workers_ = nullptr;
  std::vector<Line> lines_;
  std::vector<double> acc_;           // nu Lap psi - H (n)
  std::vector<double> c_, M_, G_;     // coefficients at a stage time (n, n, dims n)
  std::vector<double> u1_, u2_, u3_;  // stage states (n)
};

}  // namespace mfswarm
