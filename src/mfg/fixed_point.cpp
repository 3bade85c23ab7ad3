#include "mfswarm/mfg/fixed_point.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "mfg_state.hpp"
#include "mfswarm/core/thread_team.hpp"
#include "mfswarm/mfg/anderson.hpp"
#include "mfswarm/mfg/big_buffer.hpp"
#include "mfswarm/mfg/collision.hpp"

namespace mfswarm {
namespace {

using Clock = std::chrono::steady_clock;
using detail::LevelSlot;
using detail::MfgState;

constexpr double kMinMixing =
    0.1;  // smallest adapted Anderson mixing [-] (docs/model.md section 10)
// Falls of the velocity residual in a row after which a halved mixing doubles back [-].
constexpr int kGrowAfter = 3;
// Memory the reduced Anderson history may take in the plane [bytes] (see anderson_stride()).
constexpr double kAndersonBudget = 1024.0 * 1024.0 * 1024.0;

bool all_finite(const std::vector<double>& f, int threads = 1) {
  return parallel_all_of(f.data(), f.size(), threads, [](double x) { return std::isfinite(x); });
}

// Cell averages of N(mu, sd^2) on one axis: (Phi(hi) - Phi(lo)) / step.
std::vector<double> axis_density(const UniformAxis& x, double mu, double sd) {
  std::vector<double> m(x.size);
  for (int i = 0; i < x.size; ++i) {
    const double lo = x.at(i) - 0.5 * x.step, hi = x.at(i) + 0.5 * x.step;
    m[i] = 0.5 *
           (std::erf((hi - mu) / (sd * std::sqrt(2.0))) -
            std::erf((lo - mu) / (sd * std::sqrt(2.0)))) /
           x.step;
  }
  return m;
}

// Level kt of the one-population table from its slot: density mk, value, S, and per component
// the control image, grad psi and Q; on the cell team.
void store_level(detail::MfgState& st, size_t kt, const double* mk, const LevelSlot& sl,
                 PolicyTable& t) {
  const int n = st.n, dims = st.dims;
  run_range(st.cell_team(), n, [&](int i0, int i1, int) {
    for (int i = i0; i < i1; ++i) {
      const size_t c = kt * n + i;
      t.density[c] = mk[i];
      t.value[c] = sl.psi[i];
      t.flock_s[c] = sl.s2[i];
      for (int d = 0; d < dims; ++d) {
        const size_t src = static_cast<size_t>(d) * n + i, dst = c * dims + d;
        t.velocity[dst] = sl.g[src];
        t.grad_psi[dst] = sl.p[src];
        t.flock_q[dst] = sl.q2[src];
      }
    }
  });
}

// Level kt of type j's slice, added to the table's totals (density, mass-weighted value and grad
// psi, momentum); after the last type the momentum becomes the mean velocity (where no UAV is,
// the types' mass-weighted mean control).
void store_type_level(const detail::MfgState& st, int j, size_t kt, const double* mk,
                      const LevelSlot& sl, PolicyTable& t) {
  const int n = st.n, dims = st.dims;
  PolicyType& pt = t.types[j];
  const double w = pt.mass;
  for (int i = 0; i < n; ++i) {
    const size_t c = kt * n + i;
    pt.density[c] = mk[i];
    pt.value[c] = sl.psi[i];
    t.density[c] += mk[i];
    t.value[c] += w * sl.psi[i];
    t.flock_s[c] = sl.s2[i];
    for (int d = 0; d < dims; ++d) {
      const size_t src = static_cast<size_t>(d) * n + i, dst = c * dims + d;
      pt.velocity[dst] = sl.g[src];
      pt.grad_psi[dst] = sl.p[src];
      t.velocity[dst] += mk[i] * sl.g[src];  // momentum, divided by m below
      t.grad_psi[dst] += w * sl.p[src];
      t.flock_q[dst] = sl.q2[src];
    }
  }
  if (j != st.types - 1) return;
  for (int i = 0; i < n; ++i) {
    const size_t c = kt * n + i;
    for (int d = 0; d < dims; ++d) {
      double& v = t.velocity[c * dims + d];
      if (t.density[c] > 0.0) {
        v /= t.density[c];
        continue;
      }
      v = 0.0;
      for (const PolicyType& q : t.types) v += q.mass * q.velocity[c * dims + d];
    }
  }
}

}  // namespace

// What Anderson mixes. On the line: the whole control field v (nt x n), with the window of
// mfg.anderson_window columns (a few MB). In the plane the whole field does not fit: at dx = 1 m
// on the 300 m square one copy of v is 1.15 GB, and Anderson keeps 2 window + 2 of them. There it
// mixes the reduced quantity R v, v at every `stride`-th time level (and the last), sized so that
// its history stays within kAndersonBudget; the levels in between take the plain (damped Picard)
// step and the coarse correction interpolated linearly in time. In effect the part of the residual
// that is linear in time between coarse levels takes Anderson's step and the rest, which Anderson
// cannot see, the plain step with mfg.plain_mixing (its measured rates: docs/performance.md,
// "Plane solver"). A fixed point of the map is a fixed point of this iteration (a zero residual
// gives a zero correction), and v is smooth in time, so the slow modes that Anderson removes are
// represented on the coarse levels.
int anderson_stride(const Scenario& s, const Grid& g, int requested) {
  if (requested > 0) return requested;
  if (g.dims == 1) return 1;
  // Counted as 6 + 2 window values per cell and level, as before two of the copies were dropped,
  // so the strides (and the tables) stay those documented; the history now takes 4 + 2 window.
  const double per_level = (6.0 + 2.0 * s.mfg.anderson_window) * g.dims * g.cells() * 8.0;
  const int levels = std::max(2, static_cast<int>(kAndersonBudget / per_level));
  return std::max(2, (g.steps() + levels - 2) / (levels - 1));
}

// Coarse levels of the reduced Anderson: 0, stride, 2 stride, .. and the last level.
std::vector<int> coarse_levels(int nt, int stride) {
  std::vector<int> c;
  for (int k = 0; k < nt; k += stride) c.push_back(k);
  if (c.back() != nt - 1) c.push_back(nt - 1);
  return c;
}

int table_stride(const Scenario& s, int steps) {
  return (s.mfg.table_every > 0 && steps % s.mfg.table_every == 0) ? s.mfg.table_every : 1;
}

std::vector<double> initial_density(const Scenario& s, const Grid& g) {
  const std::vector<double> mx = axis_density(g.space[0], s.initial.mean_x, s.initial.std);
  std::vector<double> m;
  double mass = 0.0;
  if (g.dims == 1) {
    m = mx;
    for (double v : m) mass += v * g.space[0].step;
  } else {
    const std::vector<double> my = axis_density(g.space[1], s.initial.mean_y, s.initial.std);
    m.resize(mx.size() * my.size());
    for (size_t i = 0; i < mx.size(); ++i)
      for (size_t j = 0; j < my.size(); ++j) {
        m[i * my.size() + j] = mx[i] * my[j];
        mass += m[i * my.size() + j] * g.cell_volume();
      }
  }
  for (double& v : m) v /= mass;
  return m;
}

PolicyTable solve_mfg_on_grid(const Scenario& s, const Grid& g, const std::vector<double>& rate,
                              const SolveOptions& options) {
  return solve_mfg_on_grid(s, g, std::vector<TypeRate>{TypeRate{rate, 1.0}}, options);
}

PolicyTable solve_mfg_on_grid(const Scenario& s, const Grid& g,
                              const std::vector<TypeRate>& type_rates,
                              const SolveOptions& options) {
  const auto t_start = Clock::now();
  const Costs& k = s.costs;
  const bool flock_limit = k.w_e == 0.0 && k.baseline == BaselineSelection::flock;

  MfgState st(s, g, type_rates, std::max(1, options.threads));
  st.stop = options.stop;
  const int n = st.n, nt = st.nt, dims = st.dims, types = st.types;
  const size_t level = static_cast<size_t>(dims) * n;  // control values per level and type
  const size_t total = level * nt * types;
  const bool anderson = s.mfg.iteration == Iteration::anderson;
  const int stride = anderson ? anderson_stride(s, g, options.anderson_stride) : 1;
  const bool full = stride == 1;  // Anderson (or Picard) on the whole field, F(v) stored
  st.set_initial(initial_density(s, g));
  st.allocate_fields(MfgState::checkpoint_stride(nt, s.mfg.checkpoint_every),
                     MfgState::single_velocity(s, nt, full));

  PolicyTable t;
  SolveReport& rep = t.report;
  rep.initial_guess =
      "v = 0 at every (t, z): the swarm drifts with the wind; m = the FPK "
      "solution of that drift";
  if (const PolicyTable* warm = options.initial_policy) {
    if (warm->dims == dims && !warm->velocity.empty() && all_finite(warm->velocity)) {
      st.sample_velocity(*warm, g);
      char what[160];
      std::snprintf(what, sizeof what,
                    "warm start: v sampled from a policy table with cells of %g m and %d time "
                    "levels",
                    warm->space[0].step, warm->time.size);
      rep.initial_guess = what;
    } else {
      rep.initial_guess +=
          " (the warm start's table has another dims or a non-finite velocity and was not used)";
    }
  }
  if (flock_limit)
    rep.initial_guess +=
        "; w_e = 0 with baseline flock is solved as the limit w_e -> 0+ at w_e = " +
        std::to_string(kFlockLimitWe);
  const std::vector<int> coarse = full ? std::vector<int>{} : coarse_levels(nt, stride);
  const size_t reduced = level * coarse.size() * types;  // the coarse levels of every type
  auto mixer = std::make_unique<Anderson>(
      static_cast<int>(full ? total : reduced), anderson ? s.mfg.anderson_window : 0,
      anderson ? s.mfg.anderson_mixing : s.mfg.damping, &st.workers);
  std::vector<double> fv, xr, gr;
  detail::assign_huge(fv, full ? total : 0, 0.0);
  for (auto* f : {&xr, &gr}) detail::assign_huge(*f, reduced, 0.0);
  std::vector<int> coarse_of(full ? 0 : nt, -1);
  for (size_t c = 0; c < coarse.size(); ++c) coarse_of[coarse[c]] = static_cast<int>(c);
  // Anderson's mixing starts at mfg.anderson_mixing and is halved (with the history cleared)
  // whenever the velocity residual grows, down to 0.1: full steps where they work, the small
  // steps that docs/model.md section 12 found to converge where the couplings make the map stiff;
  // after kGrowAfter falls in a row it doubles back towards its start. A start at or below 0.1
  // is kept fixed.
  const bool adapt = anderson;
  double res_v_prev = 0.0;
  int falling = 0;  // iterations in a row whose velocity residual fell
  const double floor = 1e-12 * std::sqrt(static_cast<double>(total));  // [m/s], for v = 0 cases
  rep.status = SolveStatus::not_converged;
  rep.profile.add("setup", std::chrono::duration<double>(Clock::now() - t_start).count());
  for (int it = 1; it <= s.mfg.max_iterations; ++it) {
    double dm = 0.0, nm = 0.0, dv = 0.0, nv = 0.0;
    st.fpk_sweep(dm, nm);
    if (st.stopped()) break;
    const double beta = mixer->mixing();
    // The plain step between the coarse levels: mfg.plain_mixing, scaled with Anderson's mixing
    // when that was halved or doubled back; 0 takes Anderson's mixing itself.
    const double plain =
        full || s.mfg.plain_mixing == 0.0
            ? beta
            : std::min(1.0, s.mfg.plain_mixing * beta /
                                (anderson ? s.mfg.anderson_mixing : s.mfg.damping));
    if (full) {
      st.hjb_sweep([&](int lv, int j, LevelSlot& sl) {
        std::copy(sl.g.begin(), sl.g.end(),
                  fv.begin() + static_cast<std::ptrdiff_t>(st.v_offset(lv, j)));
      });
      for (size_t i = 0; i < total; ++i) {
        dv += (fv[i] - st.v[i]) * (fv[i] - st.v[i]);
        nv += fv[i] * fv[i];
      }
    } else {
      // The plain step v_k += plain (F(v)_k - v_k) as each level's image arrives (v_k is no longer
      // needed by this sweep), recording R v and R F(v) on the coarse levels.
      st.hjb_sweep([&](int lv, int j, LevelSlot& sl) {
        double* vk = st.v_edit(lv, j);
        const int c = coarse_of[lv];
        if (c >= 0) {
          const auto at = static_cast<std::ptrdiff_t>((j * coarse.size() + c) * level);
          std::copy(vk, vk + level, xr.begin() + at);
          std::copy(sl.g.begin(), sl.g.end(), gr.begin() + at);
        }
        double sum[2] = {0.0, 0.0};
        st.sums.run(st.cell_team(), level, sum, [&](size_t i0, size_t i1, double* part) {
          for (size_t i = i0; i < i1; ++i) {
            const double f = sl.g[i] - vk[i];
            part[0] += f * f;
            part[1] += sl.g[i] * sl.g[i];
            vk[i] += plain * f;
          }
        });
        dv += sum[0];
        nv += sum[1];
        st.v_commit(lv, j);
      });
    }
    if (st.stopped()) break;
    const double res_v = dv == 0.0 ? 0.0 : std::sqrt(dv) / std::max(std::sqrt(nv), floor);
    const double res_m = it == 1 ? 1.0 : dm / nm;
    rep.iterations = it;
    rep.residual_density.push_back(res_m);
    rep.residual_velocity.push_back(res_v);
    if (options.progress) options.progress(it, res_m, res_v);
    if (!std::isfinite(res_v) || !std::isfinite(res_m)) {
      rep.status = SolveStatus::diverged;
      rep.failure = "the residual of iteration " + std::to_string(it) + " is not finite (m " +
                    std::to_string(res_m) + ", v " + std::to_string(res_v) + ")";
      break;
    }
    if (res_v <= s.mfg.tolerance && res_m <= s.mfg.tolerance) {
      rep.status = SolveStatus::converged;
      break;
    }
    if (full && it == s.mfg.max_iterations) break;  // the table is F of the last evaluated v
    if (adapt && it > 1 && res_v > res_v_prev && mixer->mixing() > kMinMixing) {
      // The step overshot: halve it (not below 0.1, docs/model.md section 10) and forget the
      // history.
      mixer->set_mixing(std::max(0.5 * mixer->mixing(), kMinMixing));
      mixer->restart();
      falling = 0;
    } else if (adapt && it > 1 && res_v < res_v_prev && ++falling >= kGrowAfter &&
               mixer->mixing() < s.mfg.anderson_mixing) {
      // A transient overshoot (at dx = 1 m in the plane, `gust` halves twice early on) must not
      // keep the steps small for good: after kGrowAfter falls in a row the mixing doubles back.
      mixer->set_mixing(std::min(2.0 * mixer->mixing(), s.mfg.anderson_mixing));
      falling = 0;
    }
    res_v_prev = res_v;
    st.t_mix.begin();
    if (full) {
      mixer->update(st.v, fv);
    } else if (anderson && s.mfg.anderson_window > 0) {
      // Coarse correction: Anderson's step on R v minus the plain step already taken there,
      // interpolated linearly in time to every level. R F(v) is not needed after the update, so
      // gr takes the plain step's R v, x + plain f from the mixer's last x and f, minus its new x.
      mixer->update(xr, gr);
      const double* x0 = mixer->last_x();
      const double* f0 = mixer->last_f();
      for (size_t c = 0; c < coarse.size() * types; ++c)
        run_range(st.cell_team(), static_cast<int>(level), [&](int i0, int i1, int) {
          for (size_t i = c * level + i0; i < c * level + i1; ++i)
            gr[i] = x0[i] + plain * f0[i] - xr[i];
        });
      for (int j = 0; j < types; ++j)
        for (size_t c = 0; c + 1 < coarse.size(); ++c) {
          const int k0 = coarse[c], k1 = coarse[c + 1];
          const double* a = gr.data() + (j * coarse.size() + c) * level;
          const double* b = a + level;
          for (int lv = k0; lv < k1 || (lv == k1 && c + 2 == coarse.size()); ++lv)
            st.v_subtract_blend(lv, j, a, b, static_cast<double>(lv - k0) / (k1 - k0));
        }
    }
    st.t_mix.end();
  }
  mixer.reset();
  fv = {};
  xr = {};
  gr = {};

  // Final pass: the control equation solved exactly at every level, with the coefficients of the
  // last v (in the plane, whose iterate moved in place during the sweep, after one more FPK
  // sweep); the table holds that v, its Q, m, psi and grad psi at every table level.
  const int every = table_stride(s, nt - 1);
  const int ntab = (nt - 1) / every + 1;
  t.dims = dims;
  t.time = UniformAxis::nodes(0.0, g.time.back(), ntab);
  t.space = g.space;
  rep.interrupted = st.stopped();  // the table's fields stay empty
  if (rep.status != SolveStatus::diverged && !rep.interrupted) {
    if (!full) {
      double dm = 0.0, nm = 0.0;
      st.fpk_sweep(dm, nm);
    }
    const size_t tl = static_cast<size_t>(ntab);
    for (auto* f : {&t.velocity, &t.grad_psi, &t.flock_q})
      detail::assign_zero_untouched(*f, tl * level);
    for (auto* f : {&t.flock_s, &t.density, &t.value}) detail::assign_zero_untouched(*f, tl * n);
    t.collision_fraction.assign(tl, 0.0);
    // Several types: each its own slice of velocity, grad psi, density and value; the table's own
    // fields then hold the totals (density), the mean velocity (momentum over density; where no
    // UAV is, the types' mass-weighted mean) and the types' mass-weighted mean of grad psi and psi.
    if (types > 1) {
      t.types.resize(types);
      for (int j = 0; j < types; ++j) {
        PolicyType& pt = t.types[j];
        pt.mass = st.pop[j].mass;
        for (auto* f : {&pt.velocity, &pt.grad_psi}) f->assign(tl * level, 0.0);
        for (auto* f : {&pt.density, &pt.value}) f->assign(tl * n, 0.0);
      }
    }
    ControlResult worst;
    worst.converged = true;
    const double ds = s.geometry.safety_distance;
    // Once level lv's table data is taken the sweep is done with the levels >= lv of v, and of m
    // when every level is stored: their pages go back as the table fills (one population: the
    // types' fields are stored type after type).
    detail::TailRelease<double> v_done(st.v), m_done(st.m);
    detail::TailRelease<float> v32_done(st.v32);
    st.hjb_sweep(
        [&](int lv, int j, LevelSlot& sl) {
          if (lv % every == 0) {
            st.t_table.begin();
            const size_t kt = static_cast<size_t>(lv / every);
            const double* mk = st.m_at(lv, j);
            if (types == 1)
              store_level(st, kt, mk, sl, t);
            else
              store_type_level(st, j, kt, mk, sl, t);
            if (j == types - 1) {
              const double* mt = types == 1 ? mk : t.density.data() + kt * n;
              t.collision_fraction[kt] =
                  dims == 1 ? collision_fraction(mt, n, g.dx(), ds)
                            : collision_fraction(mt, st.nx, st.ny, g.dx(), g.space[1].step, ds);
            }
            st.t_table.end();
          }
          if (types == 1) {
            v_done.from(static_cast<size_t>(lv) * level);
            v32_done.from(static_cast<size_t>(lv) * level);
            if (st.checkpoint == 1) m_done.from(static_cast<size_t>(lv) * n);
          }
        },
        every, s.mfg.control_tolerance, s.mfg.control_max_iterations, &worst);
    rep.interrupted = st.stopped();
    rep.control_residual = worst.residual;
    rep.control_iterations = worst.iterations;
    const int threads = std::max(1, options.threads);
    if (!rep.interrupted && (!all_finite(t.velocity, threads) || !all_finite(t.density, threads))) {
      rep.status = SolveStatus::diverged;
      rep.failure = "the final control solve gave a non-finite velocity or density";
    }
  }

  if (types == 1) {
    t.expected_rate = type_rates[0].rate;
  } else {  // the layout's R-bar is the types' mass-weighted sum of theirs
    t.expected_rate.assign(n, 0.0);
    for (int j = 0; j < types; ++j) {
      t.types[j].expected_rate = type_rates[j].rate;
      for (int i = 0; i < n; ++i) t.expected_rate[i] += st.pop[j].mass * type_rates[j].rate[i];
    }
  }
  t.a_m = k.a_m;
  t.w_e = st.w_e;
  t.rate_unit = k.rate_unit;
  rep.profile.add("hjb", st.t_hjb.seconds, st.t_hjb.calls);
  rep.profile.add("fpk", st.t_fpk.seconds, st.t_fpk.calls);
  rep.profile.add("control", st.t_control.seconds, st.t_control.calls);
  rep.profile.add("convolution", st.t_conv.seconds, st.t_conv.calls);
  rep.profile.add("mixing", st.t_mix.seconds, st.t_mix.calls);
  rep.profile.add("table", st.t_table.seconds, st.t_table.calls);
  rep.seconds = std::chrono::duration<double>(Clock::now() - t_start).count();
  return t;
}

}  // namespace mfswarm
