// The drift ceiling over a sweep's points (ceiling_map.hpp).
#include "mfswarm/study/ceiling_map.hpp"

#include <cstdio>

#include "mfswarm/config/load.hpp"

namespace mfswarm::study {

std::vector<CeilingCell> ceiling_map(const SweepSpec& spec, const Scenario& base) {
  std::vector<CeilingCell> cells;
  for (SweepPoint& p : expand(spec, base, outside_channel_model)) {
    CeilingCell c;
    c.problem = p.problem;
    if (c.problem.empty()) {
      c.ceiling = drift_ceiling(p.scenario);
      if (c.ceiling.mass_outside > kMaxMassOutside) {
        char share[32];
        std::snprintf(share, sizeof share, "%.3g", c.ceiling.mass_outside);
        c.problem = std::string("the drift baseline's density leaves the domain (a share of ") +
                    share + "), where UAVs reflect: widen the domain or shorten time.horizon";
      }
    }
    c.point = std::move(p);
    cells.push_back(std::move(c));
  }
  return cells;
}

}  // namespace mfswarm::study
