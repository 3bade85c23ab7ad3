#include "mfswarm/mfg/best_response.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "mfg_state.hpp"
#include "mfswarm/mfg/fixed_point.hpp"
#include "mfswarm/mfg/grid.hpp"

namespace mfswarm {
namespace {

using detail::LevelSlot;
using detail::MfgState;

// The deviator's scenario: every interaction weight times `share` ((N - 1)/N; the j = i term of
// the paper's (1/N) sum_j is zero). The `gust` coupling is w_f times a constant, so it follows w_f.
Scenario scaled(Scenario s, double share) {
  s.costs.w_f *= share;
  s.costs.w_c *= share;
  return s;
}

const std::vector<double>& rate_of(const PolicyTable& others, const Grid& g) {
  if (others.dims != g.dims || static_cast<int>(others.expected_rate.size()) != g.cells())
    throw std::invalid_argument("best_response: the table was solved on another grid");
  if ((g.time.size - 1) % std::max(1, others.time.size - 1) != 0)
    throw std::invalid_argument("best_response: the table's levels are not the solver's");
  return others.expected_rate;
}

// The deviator's problem on the solver's grid: the others' control v (the table's, sampled at
// every level) and their law m (its FPK density), which every coefficient is built from.
struct Deviator {
  Scenario s;
  Grid g;
  MfgState st;
  std::vector<double> m_others;

  Deviator(const Scenario& base, const PolicyTable& others, double share, int threads)
      : s(scaled(base, share)), g(make_grid(s)), st(s, g, rate_of(others, g), threads) {
    st.set_initial(initial_density(s, g));
    st.allocate_fields(1, false);
    st.sample_velocity(others, g);
    double dm = 0.0, nm = 0.0;
    st.fpk_sweep(dm, nm);
    m_others = st.m;
  }

  // J of the control `alpha` (every level, as st.v): its own FPK density, then price().
  double cost(std::vector<double>& alpha) {
    std::swap(st.v, alpha);
    double dm = 0.0, nm = 0.0;
    st.fpk_sweep(dm, nm);
    std::swap(st.v, alpha);
    const std::vector<double> mu = std::move(st.m);
    st.m = m_others;
    return price(mu, alpha);
  }

  // The trapezoidal sum over levels of int mu (c + M |alpha|^2 / 2 - G . alpha), the running cost
  // of Proposition 1's completed square with the others' coefficients, for a control alpha whose
  // own density is mu (the table's is m_others).
  double price(const std::vector<double>& mu, const std::vector<double>& alpha) {
    const int n = st.n, dims = st.dims;
    const LevelSlot& sl = st.pop[0].slot[0];
    double total = 0.0;
    for (int k = 0; k < st.nt; ++k) {
      st.coefficients(k, 0);
      const double* mk = mu.data() + static_cast<size_t>(k) * n;
      const double* ak = alpha.data() + static_cast<size_t>(k) * dims * n;
      double level = 0.0;
      const bool closed = st.ham->closed_form();
      for (int i = 0; i < n; ++i) {
        double l = sl.c[i], a2 = 0.0;
        for (int d = 0; d < dims; ++d) {
          const double a = ak[static_cast<size_t>(d) * n + i];
          if (closed)
            l += 0.5 * sl.M[i] * a * a - sl.q2[static_cast<size_t>(d) * n + i] * a;
          else
            l -= sl.q2[static_cast<size_t>(d) * n + i] * a, a2 += a * a;
        }
        if (!closed)
          l += st.ham->running(st.pop[0].kw[i], sl.M[i], std::sqrt(a2));  // k dPi + M a^2 / 2
        level += mk[i] * l;
      }
      total += (k == 0 || k == st.nt - 1 ? 0.5 : 1.0) * level;
    }
    return total * st.dt * g.cell_volume();
  }
};

}  // namespace

BestResponse best_response(const Scenario& s, const PolicyTable& others, double share,
                           int threads) {
  Deviator dev(s, others, share, threads);
  MfgState& st = dev.st;
  const int n = st.n, nt = st.nt, dims = st.dims;
  const size_t level = static_cast<size_t>(dims) * n;
  const int ntab = others.time.size, every = (nt - 1) / std::max(1, ntab - 1);
  BestResponse out;
  out.share = share;
  PolicyTable& t = out.table;
  t.dims = dims;
  t.time = others.time;
  t.space = others.space;
  t.velocity.assign(static_cast<size_t>(ntab) * level, 0.0);
  t.value.assign(static_cast<size_t>(ntab) * n, 0.0);
  t.density.assign(static_cast<size_t>(ntab) * n, 0.0);
  t.expected_rate = others.expected_rate;
  t.a_m = others.a_m;
  t.w_e = others.w_e;
  t.rate_unit = others.rate_unit;
  t.config_yaml = others.config_yaml;
  std::vector<double> best(static_cast<size_t>(nt) * level);
  st.hjb_sweep([&](int k, int, LevelSlot& sl) {
    double* vk = best.data() + static_cast<size_t>(k) * level;
    for (int i = 0; i < n; ++i) {  // the seam's minimiser against the others' G
      double uy = 0.0;
      st.ham->velocity(st.pop[0].kw[i], sl.M[i], sl.q2[i] - sl.p[i],
                       dims == 2 ? sl.q2[n + i] - sl.p[n + i] : 0.0, vk[i], uy);
      if (dims == 2) vk[n + i] = uy;
    }
    if (k % every == 0) {
      const size_t kt = static_cast<size_t>(k / every);
      const double* mk = st.m_at(k);
      for (int i = 0; i < n; ++i) {
        t.value[kt * n + i] = sl.psi[i];
        t.density[kt * n + i] = mk[i];
        for (int d = 0; d < dims; ++d)
          t.velocity[(kt * n + i) * dims + d] = vk[static_cast<size_t>(d) * n + i];
      }
    }
    if (k == 0) {
      double v0 = 0.0;
      for (int i = 0; i < n; ++i) v0 += st.pop[0].m0[i] * sl.psi[i];
      out.value_best = v0 * dev.g.cell_volume();
    }
  });
  out.cost_best = dev.cost(best);
  out.cost_table = dev.price(dev.m_others, st.v);  // the table's own density is the others' law
  return out;
}

double deviator_cost(const Scenario& s, const PolicyTable& others, const PolicyTable& policy,
                     double share, int threads) {
  Deviator dev(s, others, share, threads);
  std::vector<double> alpha = dev.st.v;
  dev.st.sample_velocity(policy, dev.g);
  std::swap(dev.st.v, alpha);
  return dev.cost(alpha);
}

}  // namespace mfswarm
