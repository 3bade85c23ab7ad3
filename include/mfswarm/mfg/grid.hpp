#pragma once
// The solver's space-time grid. Space is cell-centred (finite volumes: m holds cell averages,
// psi and v hold cell-centre values); time has nt levels 0, dt, .., T. The struct carries `dims`
// and one axis per dimension so that the plane is a second axis, not a new type; the solver
// implements the line (dims == 1).
#include <array>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/core/axis.hpp"

namespace mfswarm {

struct Grid {
  int dims = 1;                      // 1 (line) or 2 (plane) [-]
  std::array<UniformAxis, 2> space;  // cell centres [m]: x (nx), y (ny, plane only)
  UniformAxis time;                  // time levels 0 .. T [s] (nt = steps + 1)

  int cells() const { return space[0].size * (dims == 2 ? space[1].size : 1); }
  int steps() const { return time.size - 1; }
  double dx() const { return space[0].step; }  // [m]
  double dt() const { return time.step; }      // [s]
  double cell_volume() const { return space[0].step * (dims == 2 ? space[1].step : 1.0); }
};

// The grid of a scenario: nx = round((x_max - x_min) / mfg.dx) cells (the step is adjusted so
// that the cells tile the domain exactly) and round(T / mfg.dt) steps.
Grid make_grid(const Scenario& s);

// Effective diffusion coefficient nu [m^2/s] of the positions for the scenario's wind model:
// brownian: eta^2 / 2; ou: sigma_u^2 / (2 theta^2), the long-time diffusion of dz = u dt with
// an OU gust u (equal to eta^2 / 2 when sigma_u / theta = eta).
double position_diffusion(const Scenario& s);

// The `gust` coupling's weight g of S(z) in the running cost [cost*s^2/m^2 per 1/K]: the flocking
// cost on actual velocities, with independent OU gusts E|u_i - u_j|^2 = sigma_u^2 / theta per
// axis, less the shared part of the noise: dims w_f sigma_u^2 / theta (1 - common share); 0 under
// the other couplings. The solver and the ε-Nash estimator's agents both price it.
double gust_coupling(const Scenario& s);

}  // namespace mfswarm
