#pragma once
// The movement-aware energy-per-bit floor on the line (docs/model.md section 13, "The
// movement-aware floor"): the least whole-horizon ratio E int e dt / E int R dt that any policy
// reaches when each UAV knows its own user and pays for its moves. The rate of a link depends
// only on the offset y = x - x_user, so the swarm's problem separates into one-UAV controls of y:
//   dy = (v + A) dt + eta dW       (wind.model brownian)
//   dy = (v + A + g) dt, dg = -theta g dt + sigma_u dW   (ou: the gust g is a state the UAV sees)
// Dinkelbach: lambda* is the root of F(lambda) = min over controls of E int_0^T (e(v) - lambda
// R(y)) dt, F decreasing and concave; each F is one backward HJB on an offset grid (and a gust grid
// under ou), Godunov's flux in y through the airframe's Hamiltonian seam
// (airframe/hamiltonian.hpp), an implicit step in g. Collisions, flocking and the domain's walls
// are left out.
#include <memory>
#include <vector>

#include "mfswarm/airframe/hamiltonian.hpp"
#include "mfswarm/config/scenario.hpp"

namespace mfswarm::study {

// One UAV's offset problem, in any units of rate the caller likes (the floor is in J per unit).
// The grid moves with the mean wind: node i sits at z_i = y0 + i dy, the offset y = z_i + A t at
// time t, so a UAV that flies no control keeps its node (no numerical diffusion of the drift).
struct OffsetProblem {
  double y0 = 0.0, dy = 1.0;  // the grid [m]
  int nodes = 0;              // [-]
  // R(|y|) on |y| = k rate_step, linear between, held beyond the last [bit/s], [m].
  std::vector<double> rate;
  double rate_step = 1.0;
  std::vector<double> mass;          // the initial offset law's mass per node, summing to 1 [-]
  const Hamiltonian* ham = nullptr;  // min over V of k dPi(V) + 1/2 q V^2 - omega V
  double k = 1.0, q = 0.0;           // its weights: rotary k = 1, q = 0; kinetic q = a_m [kg]
  double power = 0.0;                // P_u + a_e + Pi(0): the power of holding still [W]
  double wind = 0.0;                 // A [m/s]: the grid drifts with it
  double eta = 0.0;                  // brownian intensity [m/s^0.5]; 0 under ou
  // ou: the gust grid g_j = -G + j dg (j < gust_mass.size(), 1 node: no gust) with its
  // stationary law's mass per node, mean reversion theta [1/s] and intensity sigma_u [m/s^1.5].
  std::vector<double> gust_mass{1.0};
  double gust_step = 0.0, theta = 0.0, sigma_u = 0.0;
  double horizon = 0.0;  // T [s]
  // > 0: the objective is the simulator's, sums over the samples t_k = k sample_dt, k = 0..K
  // (K sample_dt = T), which are the integrals plus half a sample at either end (Euler–Maclaurin,
  // to O(sample_dt^2)); the end samples pay the least power e_min. 0: the integrals [s].
  double sample_dt = 0.0;
  double cfl = 0.45;  // the explicit step's share of its stability limit [-]
};

// F(lambda) and what the optimal feedback for lambda spends and delivers in expectation.
struct OffsetValue {
  double lambda = 0.0;  // [J/bit]
  double value = 0.0;   // F(lambda) = energy - lambda bits [J]
  double energy = 0.0;  // E int e dt [J]
  double bits = 0.0;    // E int R dt [bit]
  int steps = 0;        // time steps of the HJB [-]
};

// The backward HJB of one lambda. Buffers are held between calls (no allocation per step).
class OffsetControl {
 public:
  explicit OffsetControl(OffsetProblem p);
  OffsetValue evaluate(double lambda);
  const OffsetProblem& problem() const { return p_; }
  double rate_at(double y) const;  // R(|y|) from the table [bit/s]

 private:
  OffsetProblem p_;
  std::vector<double> psi_, bits_, acc_, acc_bits_;  // per node of (gust, offset) [J], [bit]
  std::vector<double> lower_, diag_, upper_;         // the gust step's factors (per gust node)
  std::vector<double> work_;                         // per node: the seam's last V* [m/s]
  std::vector<double> now_;                          // per offset node: R at the step's time
};

// The bracket and stop rule of Dinkelbach's iteration lambda <- energy / bits, safeguarded by
// bisection of the bracket [lo, hi] with F(lo) >= 0 >= F(hi).
struct DinkelbachOptions {
  double tolerance = 1e-9;  // stop when |F| <= tolerance power T, or the bracket is this narrow
  int max_evaluations = 40;
};

struct DinkelbachResult {
  double lambda = 0.0;        // lambda* [J/bit]
  OffsetValue at;             // F and the feedback's energy and bits at lambda*
  double lo = 0.0, hi = 0.0;  // the last bracket [J/bit]
  int evaluations = 0;
  bool converged = false;
};

// lambda* from lo (F(lo) >= 0 required: e.g. the instantaneous floor) [J/bit].
DinkelbachResult dinkelbach(OffsetControl& control, double lo,
                            const DinkelbachOptions& options = {});

struct MoveFloorOptions {
  // Offset step [m]; 0: min((h - h_user) / 64, s / 8), s the std of the UAVs' Gaussian widened
  // by the narrowest hotspot (or map cell) of users.
  double dy = 0.0;
  int max_nodes = 4001;  // offset nodes at most [-]
  int gust_nodes = 21;   // ou: gust nodes over +-5 stationary std [-]
  DinkelbachOptions dinkelbach;
};

struct MoveFloor {
  double energy_floor_move = 0.0;   // lambda* [J/bit]
  double energy = 0.0, bits = 0.0;  // E int e dt [J] and E int R dt [bit] of one UAV at lambda*
  double residual = 0.0;            // F(lambda*) / (power T) [-]
  int evaluations = 0;              // HJB solves [-]
  int nodes = 0, gust_nodes = 0, steps = 0;
  double y_min = 0.0, y_max = 0.0, dy = 0.0;  // the offset grid [m]
  double mass_outside = 0.0;                  // the initial offset law's share outside the grid [-]
};

// The floor of `s` (validated: geometry.dims 1, users.pairing random). Throws InputError naming
// geometry.dims for the plane, users.pairing for a sorted pairing, costs.a_m when a_m is so small
// that the explicit scheme would take more than 1e8 steps, and as ChannelParams::from.
MoveFloor move_floor(const Scenario& s, const MoveFloorOptions& options = {});

// The offset problem move_floor() solves, for tests and benchmarks; `ham` must outlive it.
OffsetProblem offset_problem(const Scenario& s, const Hamiltonian& ham,
                             const MoveFloorOptions& options = {});

}  // namespace mfswarm::study
