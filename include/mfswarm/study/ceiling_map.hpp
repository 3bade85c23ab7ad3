#pragma once
// The drift baseline's saving ceiling (drift_ceiling.hpp) over every point of a sweep: the cheap
// first stage of a regime study (`mfswarm ceiling`, docs/guide.md), which picks the cells worth a
// full solve-and-fly study.
#include <string>
#include <vector>

#include "mfswarm/study/drift_ceiling.hpp"
#include "mfswarm/study/sweep_spec.hpp"

namespace mfswarm::study {

struct CeilingCell {
  SweepPoint point;      // its `problem` is set when the cell lies outside its channel model
  DriftCeiling ceiling;  // zeros when `problem` is set
  // Why the cell has no ceiling: outside its channel model's range, or its drift density leaves
  // the domain (mass_outside > kMaxMassOutside); empty when it has one.
  std::string problem;
};

// Every point of `spec` on `base`, in the sweep's order; a sweep without axes gives one cell per
// variant. A bad value throws InputError as expand() does; a cell outside its channel model's
// range is kept with its problem.
std::vector<CeilingCell> ceiling_map(const SweepSpec& spec, const Scenario& base);

}  // namespace mfswarm::study
