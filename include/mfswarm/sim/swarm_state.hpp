#pragma once
// The state of one replication's swarm, structure-of-arrays, allocated once (docs/model.md section
// 9). Every UAV flies at the scenario's altitude h, so a position is (x, y, h); on the line y = 0.
#include <cstdint>
#include <memory>
#include <vector>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/core/rng.hpp"

namespace mfswarm {
namespace detail {
class CsMesh;  // the Cucker–Smale mesh's buffers (sim/cucker_smale_mesh.cpp)
class CsNear;  // the close pairs' lists and sub-step state (sim/cucker_smale_near.cpp)
}  // namespace detail

// Each UAV's ground user, fixed for the run: read every step, never written (N entries each).
struct UserLinks {
  std::vector<double> x;  // paired user's x [m] (N)
  std::vector<double> y;  // paired user's y [m] (N); 0 on the line
  std::vector<int> type;  // paired user's type (users.types; N); empty for one population
};

struct SwarmState {
  int n = 0;     // N [-]
  int dims = 1;  // 1 or 2
  int step = 0;  // index k of the current time t_k = k dt [-]

  std::vector<double> x, y;    // positions [m] (N); y stays 0 on the line
  std::vector<double> ux, uy;  // OU gust state u_i [m/s] (N); unused by `brownian`
  std::vector<double> vx, vy;  // control velocity v_i of the current step [m/s] (N); under a
                               // loiter the velocity of the circle's centre
  // An acceleration limit only (rotary_wing; empty otherwise): the previous step's velocities.
  std::vector<double> prev_vx, prev_vy;
  // `cucker_smale` only (empty otherwise): the next velocities, written while the step's pair
  // sums still read vx, vy, then swapped in [m/s] (N each).
  std::vector<double> cs_vx, cs_vy;
  // `cucker_smale` with repulsion only (allocated for every `cucker_smale` state, unused without
  // repulsion): each UAV's displacement over the step by the close pairs' sub-stepped flow, which
  // the wind phase adds in place of v dt [m] (N each); cs_vx, cs_vy then hold the velocity at the
  // step's end, swapped in after the wind phase.
  std::vector<double> cs_dx, cs_dy;
  // `cucker_smale` on the mesh only: its grid and FFT, made on the first step and grown with the
  // swarm's extent.
  std::shared_ptr<detail::CsMesh> cs_mesh;
  // `cucker_smale` with repulsion only: the close pairs' buffers, made on the first step.
  std::shared_ptr<detail::CsNear> cs_near;
  std::vector<double> rate;       // drawn instantaneous rate R_i at t_k [bit/s] (N)
  std::vector<double> rate_ls;    // large-scale rate (drawn LOS + shadowing, gain 1) [bit/s] (N)
  std::vector<std::uint8_t> los;  // drawn LOS state at t_k, 1 = LOS (N)
  // channel.consistency: spatial only (empty otherwise): the N(0,1) latents of each link's LOS
  // state g and shadowing z, and where its UAV was at their last update [m] (N each).
  std::vector<double> los_latent, shadow_latent, at_x, at_y;

  // Event counts of this replication [-].
  std::int64_t out_of_table = 0;  // UAV-steps outside the policy table's space or time range
  std::int64_t reflections = 0;   // reflections at the domain edges
  std::int64_t nonfinite = 0;     // UAV-steps with a non-finite position, velocity or rate
  // `cucker_smale` with repulsion: UAV-steps whose close pairs' flow did not meet its bound (a
  // partner at distance 0, or the sub-step cap), and the sub-steps flown (summed over the
  // groups of close UAVs, each flown with its own steps).
  std::int64_t cs_unresolved = 0;
  std::int64_t cs_substeps = 0;
  // `cucker_smale` with repulsion: the smallest separation of a close pair at the starts of the
  // last step's sub-steps (infinite when no pair was close) [m].
  double cs_closest = 0.0;
  // An acceleration limit: UAV-steps whose velocity change it held back.
  std::int64_t accel_limited = 0;

  // Allocates every array (zeroed); the spatial channel's only under `spatial`, the next
  // velocities only for `cucker_smale` control.
  void resize(int n, int dims, ChannelConsistency consistency = ChannelConsistency::independent,
              bool cucker_smale = false, bool accel_limit = false);
};

// Initial positions from s.initial (an isotropic Gaussian restricted to the domain: a draw outside
// is redrawn, as the solver's FPK starts from the restricted, renormalised Gaussian), OU gusts from
// their stationary law N(A, sigma_u^2 / (2 theta)) with the configured common share, zero control
// (`cucker_smale`: each velocity component N(0, sim.cs_velocity_std^2), its own Philox stream).
void init_swarm(const Scenario& s, const Rng& rng, SwarmState& state);

// Users uniform on the segment (line) or disc (plane) of s.users; random pairing is a Philox
// Fisher–Yates permutation, sorted pairing gives the UAV of x-rank i the user of x-rank i.
void init_users(const Scenario& s, const Rng& rng, const SwarmState& state, UserLinks& users);

}  // namespace mfswarm
