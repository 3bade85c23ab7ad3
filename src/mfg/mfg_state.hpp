#pragma once
// Everything one solve owns on the line or the plane: model constants on the grid, the operators
// (one FFT convolution and control solver per thread), the space-time fields and the per-level
// slots of the backward sweep. fixed_point.cpp drives it.
//
// Space-time fields are row-major in time: level k of the density m at k n, level k of the
// control v (dims x n, component-major) at k dims n. Only m and v (and, on the line, the image
// F(v)) are kept for all levels; the Hamiltonian's coefficients, psi, its gradient and the control
// image live in two slots (levels k and k + 1) during the backward sweep and are handed to a
// callback per level.
#include <functional>
#include <memory>
#include <vector>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/mfg/control.hpp"
#include "mfswarm/mfg/convolution.hpp"
#include "mfswarm/mfg/grid.hpp"
#include "mfswarm/mfg/transport.hpp"
#include "mfswarm/mfg/workers.hpp"

namespace mfswarm::detail {

// Accumulates one phase's time locally; added to the Profile once per solve.
struct PhaseClock {
  double seconds = 0.0;
  long calls = 0;
  double start = 0.0;
  void begin();
  void end();
};

// One backward-sweep slot: the level's data once its control image is known.
struct LevelSlot {
  std::vector<double> c, M, s2;  // running cost, control weight, 2 w_f S (n)
  std::vector<double> q2, p, g;  // 2 w_f Q[v], grad psi, the control image F(v) (dims n)
  std::vector<double> psi;       // value (n)
};

struct MfgState {
  MfgState(const Scenario& s, const Grid& g, const std::vector<double>& rate, int threads);

  // Model on the grid.
  int n = 0, nt = 0, dims = 1, nx = 0, ny = 1;
  double dt = 0.0, w_f = 0.0, w_c = 0.0, gust = 0.0, w_e = 0.0;
  double wind[2] = {0.0, 0.0};
  std::vector<double> energy;  // w_e (P_u + a_e) / Rbar' [cost] (n)
  std::vector<double> a;       // a_m w_e / Rbar' [cost*s^2/m^2] (n)
  std::vector<double> m0;      // initial cell averages [1/m^dims] (n)
  // Space-time fields.
  std::vector<double> v;  // control iterate [m/s] (nt dims n)
  std::vector<double> m;  // density (nt n)

  Workers workers;
  std::vector<std::unique_ptr<FftConvolution>> conv;  // one per thread
  std::vector<std::unique_ptr<ControlSolver>> control;
  int kernel = 0, phi_kernel = -1;  // FFT kernel ids: 1/K, and phi for `collision`
  FpkStepper fpk;
  HjbStepper hjb;
  LevelSlot slot[2];
  std::vector<double> b0, b1, mnew;     // drift (dims n), an FPK level (n)
  std::vector<double> work[2], out[2];  // per-thread convolution input and output (n)
  std::vector<double> S, C, phi;        // per-level convolution results (n)
  PhaseClock t_fpk, t_hjb, t_conv, t_control, t_mix, t_table;

  // Resident size of everything but the space-time fields v and m for n cells (nx x ny) and
  // `threads` threads [bytes]: the model on the grid, the slots, the work arrays, the FPK and HJB
  // steppers, and per thread a convolution (1 or 2 kernels) and a control solver.
  static double work_bytes(int nx, int ny, int dims, int threads, bool collision);

  double* v_at(int k) { return v.data() + static_cast<size_t>(k) * dims * n; }
  double* m_at(int k) { return m.data() + static_cast<size_t>(k) * n; }

  // FPK forward from m0 with the drift A + v; m in place. Adds sum |m_new - m_old| and
  // sum |m_new| over all levels in level order to dm and nm.
  void fpk_sweep(double& dm, double& nm);
  // Backward HJB sweep with the Hamiltonian of (m, v). For every level k (from nt - 1 to 0) the
  // slot of level k holds its coefficients, psi, p and the Jacobi image g = F(v)_k; then
  // on_level(k, slot) runs. With exact = true the image is the deflated-CG solution of the
  // control equation from that warm start instead, q2 then its 2 w_f Q, and `worst` collects
  // the CG results.
  void hjb_sweep(const std::function<void(int, LevelSlot&)>& on_level, bool exact = false,
                 double tol = 0.0, int max_it = 0, ControlResult* worst = nullptr);

 private:
  void coefficients(int k, LevelSlot& sl);
  void control_level(int k, LevelSlot& sl, bool exact, double tol, int max_it,
                     ControlResult* worst);
};

}  // namespace mfswarm::detail
