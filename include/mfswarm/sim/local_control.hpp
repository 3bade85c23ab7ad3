#pragma once
// `local` control (docs/model.md section 9): the mean field's minimisation with the UAV's own rate
// R [bit/s] in place of R-bar, from the table's stored terms, through the Hamiltonian seam
// (airframe/hamiltonian.hpp): u* of k dPi(|u|) + (a + 2 w_f S) |u|^2 / 2 - (2 w_f Q - grad psi).u
// with the energy weights of w_e rate_unit / R. For the closed form (kinetic) that is
// Proposition 1, v = (2 w_f Q - grad psi) / (a_m w_e rate_unit / R + 2 w_f S) per component;
// with R = R-bar(z) it equals the table's v*(t, z) to interpolation accuracy.
#include "mfswarm/airframe/hamiltonian.hpp"
#include "mfswarm/policy/sampler.hpp"

namespace mfswarm {

void local_control(const Hamiltonian& h, const PolicyTable& table, const PolicySample& s,
                   double own_rate, double* v);

}  // namespace mfswarm
