#pragma once
// The drift baseline's saving ceiling (drift_ceiling.hpp) over every point of a sweep: the cheap
// first stage of a regime study (`mfswarm ceiling`, docs/guide.md), which picks the cells worth a
// full solve-and-fly study.
#include <string>
#include <vector>

#include "mfswarm/study/drift_ceiling.hpp"
#include "mfswarm/study/move_floor.hpp"
#include "mfswarm/study/sweep_spec.hpp"

namespace mfswarm::study {

struct CeilingCell {
  SweepPoint point;      // its `problem` is set when the cell lies outside its channel model
  DriftCeiling ceiling;  // zeros when `problem` is set
  // Why the cell has no ceiling: outside its channel model's range, or its drift density leaves
  // the domain (mass_outside > kMaxMassOutside); empty when it has one.
  std::string problem;
  // The movement-aware floor (move_floor.hpp) and its ceiling 1 - E_move / E_drift,horizon on
  // the line (ceiling.floor.energy_floor_move repeats E_move); NaN in the plane, or with
  // move_problem saying why.
  MoveFloor move;
  double move_ceiling = 0.0;  // [-]
  std::string move_problem;
  bool has_move() const { return problem.empty() && move_problem.empty(); }
};

// Every point of `spec` on `base`, in the sweep's order; a sweep without axes gives one cell per
// variant. A bad value throws InputError as expand() does; a cell outside its channel model's
// range is kept with its problem. Line cells get the movement-aware floor too (a second or so
// each); the plane's cells do not (move_problem says so).
std::vector<CeilingCell> ceiling_map(const SweepSpec& spec, const Scenario& base);

}  // namespace mfswarm::study
