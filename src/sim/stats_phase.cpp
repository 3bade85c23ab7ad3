// The statistics phase of a step (step.hpp): collision figures from the counted pairs, energy and
// energy per bit of every UAV, the swarm's mean rate, speed, centre and spread.
#include <array>
#include <cmath>

#include "mfswarm/sim/collisions.hpp"
#include "mfswarm/sim/step.hpp"
#include "sim_internal.hpp"

namespace mfswarm {

StepSample stats_phase(const StepParams& p, const SwarmState& st, StepScratch& sc, bool counted) {
  StepSample s;
  const int n = st.n;
  if (n == 0) return s;
  const double nn = static_cast<double>(n);
  if (counted) {
    const CollisionCount& c = sc.last_count;
    s.collisions_counted = true;
    s.collision_fraction = 2.0 * static_cast<double>(c.pairs) / (nn * nn);
    s.uavs_in_collision = static_cast<double>(c.uavs_in_collision) / nn;
    s.min_distance = c.pairs > 0 ? c.min_pair_distance
                     : !std::isnan(c.min_distance)
                         ? c.min_distance
                         : closest_pair_distance(p.dims, n, st.x.data(), st.y.data(), sc.order);
  }
  // Energy e_i = 1/2 a_m |v_i|^2 + P_u + a_e [W] (kinetic) or P(|v_i + l|, n) + P_u + a_e with the
  // loiter's circling velocity l (rotary_wing); per bit e_i / R_i [J/bit]. Sums per slab, added
  // in slab order (the same for any thread count). The speed is the airspeed |v_i + l|.
  const LoiterState lo = loiter_at(p, st.step);
  for_slabs(sc.pool, n, [&](int k, int i0, int i1) {
    double sum_e = 0.0, sum_r = 0.0, sum_epb = 0.0, sum_speed = 0.0, sum_x = 0.0;
    if (p.rotary) {
      const RotorPowerAt power = p.rotor_power;
      for (int i = i0; i < i1; ++i) {
        const double ax = st.vx[i] + lo.lx, ay = st.vy[i] + lo.ly;
        const double speed = std::sqrt(ax * ax + ay * ay);
        const double e = power(speed) + p.power_w;
        sc.epb[i] = e / st.rate[i];
        sum_e += e;
        sum_r += st.rate[i];
        sum_epb += sc.epb[i];
        sum_speed += speed;
        sum_x += st.x[i];
      }
    } else {
      for (int i = i0; i < i1; ++i) {
        const double v2 = st.vx[i] * st.vx[i] + st.vy[i] * st.vy[i];
        const double e = 0.5 * p.a_m * v2 + p.power_w;
        sc.epb[i] = e / st.rate[i];
        sum_e += e;
        sum_r += st.rate[i];
        sum_epb += sc.epb[i];
        sum_speed += std::sqrt(v2);
        sum_x += st.x[i];
      }
    }
    sc.sums[k] = {sum_e, sum_r, sum_epb, sum_speed, sum_x};
  });
  std::array<double, 5> sum{};
  for (const auto& part : sc.sums)
    for (int j = 0; j < 5; ++j) sum[j] += part[j];
  s.epb_mean = sum[2] / nn;
  s.epb_swarm = sum[0] / sum[1];
  s.mean_rate = sum[1] / nn;
  s.mean_speed = sum[3] / nn;
  s.mean_x = sum[4] / nn;
  for_slabs(sc.pool, n, [&](int k, int i0, int i1) {
    double sxx = 0.0;
    for (int i = i0; i < i1; ++i) sxx += (st.x[i] - s.mean_x) * (st.x[i] - s.mean_x);
    sc.sums[k][0] = sxx;
  });
  double sxx = 0.0;
  for (const auto& part : sc.sums) sxx += part[0];
  s.var_x = sxx / nn;
  s.epb_median = detail::median(sc.epb.data(), n, sc.pool, sc.median);
  return s;
}

}  // namespace mfswarm
