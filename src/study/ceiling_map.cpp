// The drift ceiling over a sweep's points (ceiling_map.hpp).
#include "mfswarm/study/ceiling_map.hpp"

#include <cmath>
#include <cstdio>

#include "mfswarm/config/load.hpp"
#include "mfswarm/core/error.hpp"

namespace mfswarm::study {

namespace {

// The points of a sweep without axes: each variant is one cell of `base` with its overrides.
std::vector<SweepPoint> variant_points(const SweepSpec& spec, const Scenario& base) {
  std::vector<SweepPoint> points;
  for (const SweepVariant& v : spec.variants) {
    SweepPoint p;
    p.name = point_name(points.size(), v.name);
    p.variant = v.name;
    p.overrides = v.overrides;
    p.scenario = apply_overrides(base, p.overrides);
    points.push_back(std::move(p));
  }
  return points;
}

}  // namespace

std::vector<CeilingCell> ceiling_map(const SweepSpec& spec, const Scenario& base) {
  std::vector<CeilingCell> cells;
  for (SweepPoint& p : spec.keys().empty() ? variant_points(spec, base)
                                           : expand(spec, base, outside_channel_model)) {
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
    c.move_ceiling = NAN;
    if (!c.problem.empty()) {
      c.move_problem = c.problem;
    } else {
      try {
        c.move = move_floor(p.scenario);
        c.ceiling.floor.energy_floor_move = c.move.energy_floor_move;
        c.move_ceiling = 1.0 - c.move.energy_floor_move / c.ceiling.energy_drift_horizon;
      } catch (const InputError& e) {
        c.move_problem = e.what();
      }
    }
    c.point = std::move(p);
    cells.push_back(std::move(c));
  }
  return cells;
}

}  // namespace mfswarm::study
