#include "mfswarm/sim/local_control.hpp"

namespace mfswarm {

void local_control(const Hamiltonian& h, const PolicyTable& table, const PolicySample& s,
                   double own_rate, double* v) {
  const EnergyWeights e = h.local_weights(table.w_e, table.rate_unit, own_rate);
  const double q = e.a + s.flock_s;
  double vy = 0.0;
  h.velocity(e.k, q, s.flock_q[0] - s.grad_psi[0],
             table.dims == 2 ? s.flock_q[1] - s.grad_psi[1] : 0.0, v[0], vy);
  if (table.dims == 2) v[1] = vy;
}

}  // namespace mfswarm
