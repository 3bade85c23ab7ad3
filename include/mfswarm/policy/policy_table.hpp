#pragma once
// The policy table: what the mean-field solver hands to the agent simulator (and to policy.h5).
// mfg and sim never include each other; they meet only here.
//
// Layout: fields are row-major over (t, x[, y]); a vector field stores `dims` components innermost.
// With nt time levels and nx [x ny] cells, a scalar field has nt*nx[*ny] values and a vector field
// nt*nx[*ny]*dims values.
#include <array>
#include <string>
#include <vector>

#include "mfswarm/core/axis.hpp"
#include "mfswarm/core/profile.hpp"

namespace mfswarm {

enum class SolveStatus { converged, not_converged, diverged };
const char* to_string(SolveStatus s);

// How the fixed point went.
struct SolveReport {
  SolveStatus status = SolveStatus::not_converged;
  int iterations = 0;
  std::vector<double> residual_density;   // relative change of m per iteration [-]
  std::vector<double> residual_velocity;  // relative change of v per iteration [-]
  std::string initial_guess;              // how the iteration started (uniqueness is not known)
  Profile profile;                        // time per phase: hjb, fpk, control, convolution, ...
  double seconds = 0.0;                   // wall time of the whole solve [s]
  double control_residual = 0.0;  // largest relative residual of the final per-level control
                                  // solve (M - 2 w_f K_m) v = -grad psi [-]
  int control_iterations = 0;     // most CG iterations any level of that final solve took [-]
  std::string failure;            // when diverged: what was not finite, for the user's message
  bool interrupted = false;       // stopped by SolveOptions::stop: the fields are incomplete
};

// The fields a table holds: all of them, or what a flight needs unless it uses `local` control
// (Proposition 1 with the UAV's own rate, which also needs grad_psi, flock_q and flock_s): the
// velocity, expected_rate and collision_fraction, the others left empty. A simulation under
// `table` control reads a sixth of the file's fields so.
enum class PolicyFields { all, flight };

// One user type's own fields (users.types; docs/model.md section 6, "Types"), in the table's
// shapes; a table of one population has none. The table's own fields then hold the totals:
// density the sum of the types', velocity the mean (momentum over density), grad_psi and value
// the types' mass-weighted means, expected_rate the layout's R-bar (sum_k pi_k R-bar_k);
// flock_q, flock_s and the collision fraction are the interaction's, shared by every type.
struct PolicyType {
  std::string name;                        // "hotspot 0", "bin 1"
  std::string users;                       // which users it holds, for `info` and the file
  double mass = 1.0;                       // pi_k [-]
  std::vector<double> velocity, grad_psi;  // [m/s], [cost/m] (nt x cells x dims)
  std::vector<double> density, value;      // [1/m^dims], [cost*s] (nt x cells)
  std::vector<double> expected_rate;       // R-bar_k [bit/s] (cells)
};

struct PolicyTable {
  int dims = 1;  // 1 (line) or 2 (plane)
  PolicyFields fields = PolicyFields::all;
  UniformAxis time;                  // time levels 0 .. T [s] (nt)
  std::array<UniformAxis, 2> space;  // cell centres [m]: x (nx), y (ny, plane only)

  std::vector<double> velocity;            // v*(t,z) [m/s] (nt x nx [x ny] x dims)
  std::vector<double> grad_psi;            // grad psi(t,z) [cost/m] (nt x nx [x ny] x dims)
  std::vector<double> flock_q;             // 2 w_f Q(t,z) [cost*s/m] (nt x nx [x ny] x dims)
  std::vector<double> flock_s;             // 2 w_f S(t,z) [cost*s^2/m^2] (nt x nx [x ny])
  std::vector<double> density;             // m(t,z), integrates to 1 [1/m^dims] (nt x nx [x ny])
  std::vector<double> value;               // psi(t,z) [cost*s] (nt x nx [x ny])
  std::vector<double> expected_rate;       // R-bar(z) over users, LOS, shadowing, fading [bit/s]
                                           // (nx [x ny])
  std::vector<double> collision_fraction;  // MF prediction: int int m m 1(|z-y| < d_s) [-] (nt)

  // Constants that turn the stored terms into Proposition 1 with a UAV's own rate R [bit/s]:
  //   v = (flock_q - grad_psi) / (a_m * w_e * rate_unit / R + flock_s)
  double a_m = 1.0;        // [kg]
  double w_e = 1.0;        // [-]
  double rate_unit = 1e6;  // [bit/s]

  // The scenario's best expected rate of one link and energy-per-bit floor (docs/model.md
  // section 13); 0 when unknown (a file from before they were stored). A rotary airframe's hover
  // floor and, under a loiter, its best orbit-averaged rate and floor (channel/energy_floor.hpp;
  // hover_floor = energy_floor and the loiter's 0 otherwise).
  double rate_best = 0.0;         // [bit/s]
  double energy_floor = 0.0;      // [J/bit]
  double hover_floor = 0.0;       // [J/bit]
  double loiter_rate_best = 0.0;  // [bit/s]
  double loiter_floor = 0.0;      // [J/bit]

  // Several user types: each one's slice (empty for one population).
  std::vector<PolicyType> types;

  SolveReport report;
  std::string config_yaml;  // effective config that produced the table (provenance)

  int cells() const { return space[0].size * (dims == 2 ? space[1].size : 1); }
};

// The table with its axes, velocity and report only (what a warm start reads; the other fields
// are freed).
PolicyTable velocity_only(PolicyTable table);

// The bytes its fields hold in memory (what a simulation flying it keeps resident).
double resident_bytes(const PolicyTable& table);

// Shape and finiteness checks of the fields the table holds (table.fields); returns a list of
// what is wrong (empty when the table is valid). The finiteness scans are split over `threads`
// threads.
std::vector<std::string> check(const PolicyTable& table, int threads = 1);

}  // namespace mfswarm
