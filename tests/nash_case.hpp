#pragma once
// The scenario of the ε-Nash tests, shared by the mean field's (mfg_best_response_test.cpp) and
// the estimator's (study_nash_test.cpp): the paper's line shortened to 100 m and 10 s on 1 m
// cells under the `collision` coupling (w_c = 3), whose interaction moves the best response by
// centimetres per second at small N; agents step at 0.1 s.
#include "mfswarm/config/scenario.hpp"

namespace mfswarm::test {

inline Scenario collision_line() {
  Scenario s = paper_defaults();
  s.geometry.x_max = 100.0;
  s.users.center_x = 50.0;
  s.users.extent = 20.0;
  s.initial.mean_x = 70.0;
  s.horizon = 10.0;
  s.mfg.dx = 1.0;
  s.mfg.dt = 0.1;
  s.sim.dt = 0.1;
  s.costs.congestion = Congestion::collision;
  s.costs.w_c = 3.0;
  return s;
}

}  // namespace mfswarm::test
