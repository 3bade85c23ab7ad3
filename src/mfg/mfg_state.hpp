#pragma once
// Everything one solve owns on the line or the plane: model constants on the grid, the operators
// (one FFT convolution and control solver per thread), the space-time fields and the per-level
// slots of the backward sweep. fixed_point.cpp drives it.
//
// Populations (users.types; docs/model.md section 6, "Types"): K user types, each with its own
// rate R-bar_k, mass pi_k, initial density pi_k m_0, value psi_k, density m_k and control v_k.
// Every interaction (S, Q, C, the couplings) is computed once per level from the totals
// m = sum_j m_j and m v = sum_j m_j v_j and handed to every population. K = 1 is the one-population
// game, with the same arithmetic as before populations.
//
// Space-time fields are row-major in time, type after type: level k of type j's density at
// (j kept + k) n (kept levels: every one, or the checkpoints), level k of its control v
// (dims x n, component-major) at (j nt + k) dims n, so that Anderson mixes all types' controls as
// one vector. Only m and v (and, on the line, the image F(v)) are kept for all levels; the
// Hamiltonian's coefficients, psi, its gradient and the control image live in two slots per type
// (levels k and k + 1) during the backward sweep and are handed to a callback per level and type.
#include <atomic>
#include <functional>
#include <memory>
#include <vector>

#include "mfswarm/airframe/hamiltonian.hpp"
#include "mfswarm/config/scenario.hpp"
#include "mfswarm/mfg/control.hpp"
#include "mfswarm/mfg/control_curve.hpp"
#include "mfswarm/mfg/convolution.hpp"
#include "mfswarm/mfg/fixed_point.hpp"
#include "mfswarm/mfg/grid.hpp"
#include "mfswarm/mfg/transport.hpp"
#include "mfswarm/mfg/workers.hpp"
#include "mfswarm/policy/policy_table.hpp"

namespace mfswarm::detail {

// Accumulates one phase's time locally; added to the Profile once per solve.
struct PhaseClock {
  double seconds = 0.0;
  long calls = 0;
  double start = 0.0;
  void begin();
  void end();
};

// One backward-sweep slot of one population: the level's data once its control image is known.
// s2 and q2 are the interaction's, the same in every population's slot.
struct LevelSlot {
  std::vector<double> c, M, s2;  // running cost, control weight, 2 w_f S (n)
  std::vector<double> q2, p, g;  // 2 w_f Q[v], grad psi, the control image F(v) (dims n)
  std::vector<double> psi;       // value (n)
};

// One population's model on the grid (a user type; the whole swarm when K = 1).
struct Population {
  double mass = 1.0;           // pi_k [-]
  std::vector<double> energy;  // w_e (P_u + a_e + Pi(0)) / Rbar_k' [cost] (n)
  std::vector<double> a;       // closed form: a_m w_e / Rbar_k' [cost*s^2/m^2]; else 0 (n)
  std::vector<double> kw;      // an airframe's energy weight w_e / Rbar_k' [cost/W]; else 0 (n)
  std::vector<double> m0;      // initial cell averages, pi_k m_0 [1/m^dims] (n)
  LevelSlot slot[2];
  std::vector<double> block;  // its levels of the loaded checkpoint block ((checkpoint - 1) n)
};

struct MfgState {
  // One population of rate `rate` (g.cells()) [bit/s] and mass 1.
  MfgState(const Scenario& s, const Grid& g, const std::vector<double>& rate, int threads);
  // K populations.
  MfgState(const Scenario& s, const Grid& g, const std::vector<TypeRate>& types, int threads);

  // Model on the grid.
  int n = 0, nt = 0, dims = 1, nx = 0, ny = 1, types = 1;
  double dt = 0.0, w_f = 0.0, w_c = 0.0, gust = 0.0, w_e = 0.0;
  double wind[2] = {0.0, 0.0};
  // The running cost's control part (airframe/hamiltonian.hpp): Proposition 1's closed form
  // for kinetic, the power curve's minimisation for rotary_wing.
  FlightModel flight;
  std::unique_ptr<Hamiltonian> ham;
  std::vector<Population> pop;  // (types)
  // Space-time fields. The control iterate [m/s] (nt dims n) in v, or in single precision in v32
  // (velocity_storage; docs/model.md section 10, "Long horizons"); read and write it by level.
  std::vector<double> v;
  std::vector<float> v32;
  bool single = false;
  // Density: every level (nt n) when checkpoint == 1; else level j checkpoint at slot j, and the
  // levels between two checkpoints recomputed by the FPK into `block` when the backward sweep
  // reaches them (docs/model.md section 10, "Density checkpoints").
  std::vector<double> m;
  int checkpoint = 1;  // levels between stored density levels [steps]
  int kept = 0;        // density levels stored per type
  int loaded = -1;     // the block in every population's `block`, -1 none

  Workers workers;
  BlockSums sums;  // the per-level sums over cells (residuals), the same bits for any thread count
  Workers* cell_team() { return mfswarm::cell_team(&workers, dims); }
  std::vector<std::unique_ptr<FftConvolution>> conv;         // one per thread
  std::vector<std::unique_ptr<ControlSolver>> control;       // the closed form's, one population
  std::vector<std::unique_ptr<CurveControl>> curve_control;  // an airframe's, or several types
  int kernel = 0, phi_kernel = -1;  // FFT kernel ids: 1/K, and phi for `collision`
  FpkStepper fpk;
  HjbStepper hjb;
  std::vector<double> b0, b1, mnew;     // drift (dims n), an FPK level (n)
  std::vector<double> work[2], out[2];  // per-thread convolution input and output (n)
  std::vector<double> S, C, phi;        // per-level convolution results (n)
  std::vector<double> mtot, mvtot;      // several types: the level's total m (n) and m v (dims n)
  PhaseClock t_fpk, t_hjb, t_conv, t_control, t_mix, t_table;
  // SolveOptions::stop: once it is true the sweeps return at the next level, leaving their fields
  // incomplete (the solve is abandoned).
  const std::atomic<bool>* stop = nullptr;
  bool stopped() const { return stop != nullptr && stop->load(std::memory_order_relaxed); }

  // Resident size of everything but the space-time fields v and m for n cells (nx x ny) and
  // `threads` threads [bytes]: the model on the grid, the slots, the work arrays, the FPK and HJB
  // steppers, and per thread a convolution (1 or 2 kernels) and a control solver.
  // An airframe's control solver (`curve`) keeps 8 vector and 4 scalar fields more per thread and
  // type; K types (`types`) keep their slots and constants each.
  static double work_bytes(int nx, int ny, int dims, int threads, bool collision,
                           bool curve = false, int types = 1);

  // Levels between density checkpoints for nt levels and mfg.checkpoint_every = `requested`:
  // `requested` when > 0; automatic: 1 up to kPlainLevels levels, else ceil(sqrt(nt)).
  static int checkpoint_stride(int nt, int requested);
  // Density levels held for nt levels at that stride, checkpoints and block [levels].
  static double density_levels(int nt, int stride);
  static constexpr int kPlainLevels = 1024;  // the paper's 40 s at 0.05 s has 801

  // Whether v is stored in single precision: mfg.velocity_storage, automatic = beyond kPlainLevels
  // levels; never when Anderson mixes the whole field (`full`), which needs it in double.
  static bool single_velocity(const Scenario& s, int nt, bool full);

  // Every population's initial density pi_k m0 (n) from the swarm's m0.
  void set_initial(const std::vector<double>& m0);

  // Allocates v (in single precision when `single_v`) and m for nt levels of every type (zero),
  // the density checkpointed every `stride` levels.
  void allocate_fields(int stride, bool single_v);

  // Values of v per level and type, and offsets of type j's level k in v.
  size_t level_values() const { return static_cast<size_t>(dims) * n; }
  size_t v_offset(int k, int j) const { return (static_cast<size_t>(j) * nt + k) * level_values(); }
  // Level k of type j's v (dims n): in place when stored in double, else converted into `scratch`.
  const double* v_read(int k, int j, std::vector<double>& scratch) {
    if (!single) return v_at(k, j);
    const float* src = v32.data() + v_offset(k, j);
    std::copy(src, src + level_values(), scratch.begin());
    return scratch.data();
  }
  // v_kj -= (1 - w) a + w b (dims n values each), on the cell team, in v's own precision: the
  // coarse Anderson correction interpolated to level k.
  void v_subtract_blend(int k, int j, const double* a, const double* b, double w) {
    const size_t o = v_offset(k, j);
    run_range(cell_team(), dims * n, [&](int i0, int i1, int) {
      for (int i = i0; i < i1; ++i) {
        const double d = (1.0 - w) * a[i] + w * b[i];
        if (single)
          v32[o + i] = static_cast<float>(static_cast<double>(v32[o + i]) - d);
        else
          v[o + i] -= d;
      }
    });
  }
  // Level k of type j's v to change in place; v_commit(k, j) stores the change (one at a time).
  double* v_edit(int k, int j) {
    if (!single) return v_at(k, j);
    v_read(k, j, vedit);
    return vedit.data();
  }
  void v_commit(int k, int j) {
    if (single) v_put(k, j, vedit.data());
  }
  // Stores level k of type j's v from `in` (dims n).
  void v_put(int k, int j, const double* in) {
    const size_t len = level_values(), o = v_offset(k, j);
    if (single)
      for (size_t i = 0; i < len; ++i) v32[o + i] = static_cast<float>(in[i]);
    else
      std::copy(in, in + len, v.begin() + static_cast<std::ptrdiff_t>(o));
  }
  // Every level of every type's v from a table's velocity (its type slices when it has several),
  // sampled at the level's time and each cell centre (policy/sampler.hpp: exact at the table's own
  // levels and cells); levels split over the threads.
  void sample_velocity(const PolicyTable& table, const Grid& g);
  // S, Q, C from the totals, and every population's coefficients c, M, s2, q2 of level k into its
  // slot `parity`.
  void coefficients(int k, int parity);

  // Level k of type j's density: with checkpoints, k must be a checkpoint or in the loaded block.
  double* m_at(int k, int j = 0) {
    if (checkpoint == 1) return m.data() + (static_cast<size_t>(j) * kept + k) * n;
    if (k % checkpoint == 0) return m.data() + (static_cast<size_t>(j) * kept + k / checkpoint) * n;
    return pop[j].block.data() + static_cast<size_t>(k % checkpoint - 1) * n;
  }
  // The total density of level k: type 0's own when there is one type, else into mtot.
  const double* m_total(int k);

  // FPK forward from m0 with the drift A + v, type by type; m in place. Adds sum |m_new - m_old|
  // and sum |m_new| over the stored levels (every level, or the checkpoints) in level and type
  // order to dm and nm. Returns early, with m incomplete, once stopped().
  void fpk_sweep(double& dm, double& nm);
  // Backward HJB sweep with the Hamiltonian of (m, v). For every level k (from nt - 1 to 0) the
  // slots of level k hold its coefficients, psi, p and the Jacobi image g = F(v)_k of every type;
  // then on_level(k, j, slot) runs for each type j. On the levels k that are multiples of
  // exact_every (none when 0) the image is the control equation's solution from that warm start
  // instead (deflated CG, or Newton), q2 then its 2 w_f Q, and `worst` collects the solves'
  // results: the final pass solves exactly only the levels its table keeps, since the others'
  // images are not used. Returns early once stopped().
  void hjb_sweep(const std::function<void(int, int, LevelSlot&)>& on_level, int exact_every = 0,
                 double tol = 0.0, int max_it = 0, ControlResult* worst = nullptr);

 private:
  void init(const Scenario& s, const Grid& g, const std::vector<TypeRate>& types);
  // The density levels of block b (those after checkpoint b up to the next) of every type, from
  // its checkpoint with the same steps as fpk_sweep, so they are bit-identical to the levels it
  // computed.
  void load_block(int b);
  // The FPK steps of fpk_sweep and load_block for type j: mnew holds level k0 and is stepped to k1
  // with the drift A + v_j, on_level(k, mnew) after each level k in (k0, k1].
  template <class OnLevel>
  void advance(int j, int k0, int k1, OnLevel&& on_level);
  void drift(int k, int j, std::vector<double>& b);  // A + v_j at level k (dims n)
  double* v_at(int k, int j) { return v.data() + v_offset(k, j); }
  std::vector<double> vdrift, vcoef, vedit;  // levels of v read from single precision (dims n)
  // The control images (or exact solutions) of level k for every type, slots `parity`.
  void control_level(int k, int parity, bool exact, double tol, int max_it, ControlResult* worst);
};

}  // namespace mfswarm::detail
