#include "mfg_state.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "mfswarm/core/units.hpp"
#include "mfswarm/mfg/big_buffer.hpp"
#include "mfswarm/mfg/fixed_point.hpp"
#include "mfswarm/policy/sampler.hpp"

namespace mfswarm::detail {
namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::vector<double> kernel_weights(const Scenario& s, const Grid& g) {
  if (g.dims == 1) return interaction_weights(g.space[0].size, g.dx(), s.mfg.gamma, s.mfg.beta);
  return interaction_weights(g.space[0].size, g.space[1].size, g.dx(), g.space[1].step, s.mfg.gamma,
                             s.mfg.beta);
}

}  // namespace

void PhaseClock::begin() { start = now(); }
void PhaseClock::end() {
  seconds += now() - start;
  ++calls;
}

MfgState::MfgState(const Scenario& s, const Grid& g, const std::vector<double>& rate, int threads)
    : MfgState(s, g, std::vector<TypeRate>{TypeRate{rate, 1.0}}, threads) {}

MfgState::MfgState(const Scenario& s, const Grid& g, const std::vector<TypeRate>& types_in,
                   int threads)
    : n(g.cells()),
      nt(g.time.size),
      dims(g.dims),
      nx(g.space[0].size),
      ny(g.dims == 2 ? g.space[1].size : 1),
      types(static_cast<int>(types_in.size())),
      flight(s.airframe, s.costs.a_m),
      ham(make_hamiltonian(flight)),
      workers(threads),
      fpk(s.mfg.scheme, nx, ny, g.dx(), g.dims == 2 ? g.space[1].step : g.dx(),
          position_diffusion(s)),
      hjb(s.mfg.scheme, nx, ny, g.dx(), g.dims == 2 ? g.space[1].step : g.dx(),
          position_diffusion(s), s.wind.mean_x, g.dims == 2 ? s.wind.mean_y : 0.0) {
  init(s, g, types_in);
}

void MfgState::init(const Scenario& s, const Grid& g, const std::vector<TypeRate>& types_in) {
  const Costs& k = s.costs;
  const bool flock_limit = k.w_e == 0.0 && k.baseline == BaselineSelection::flock;
  w_e = flock_limit ? kFlockLimitWe : k.w_e;
  dt = g.dt();
  wind[0] = s.wind.mean_x;
  wind[1] = dims == 2 ? s.wind.mean_y : 0.0;
  w_f = k.w_f;
  w_c = k.congestion == Congestion::collision ? k.w_c : 0.0;
  gust = gust_coupling(s);
  const double power = dbm_to_watt(s.channel.tx_power_dbm) + k.a_e;  // [W]
  const double hold = ham->hold_power();                             // Pi(0) [W]
  pop.resize(types);
  for (int j = 0; j < types; ++j) {
    Population& p = pop[j];
    p.mass = types_in[j].mass;
    const std::vector<double>& rate = types_in[j].rate;
    p.energy.resize(n);
    p.a.resize(n);
    p.kw.resize(n);
    for (int i = 0; i < n; ++i) {
      const double r = rate[i] / k.rate_unit;  // Rbar_k in rate units
      const EnergyWeights e = ham->solver_weights(w_e, r);
      p.energy[i] = w_e * (power + hold) / r;
      p.a[i] = e.a;
      p.kw[i] = e.k;
    }
    for (LevelSlot& sl : p.slot) {
      for (auto* f : {&sl.c, &sl.M, &sl.s2, &sl.psi}) f->assign(n, 0.0);
      for (auto* f : {&sl.q2, &sl.p, &sl.g}) f->assign(static_cast<size_t>(dims) * n, 0.0);
    }
  }
  const std::vector<double> wk = kernel_weights(s, g);
  std::vector<double> wphi;
  if (w_c != 0.0)
    wphi = dims == 1 ? collision_kernel_weights(nx, g.dx(), k.collision_width)
                     : collision_kernel_weights(nx, ny, g.dx(), g.space[1].step, k.collision_width);
  // One population under the closed form keeps its linear solve, component by component; an
  // airframe, or several types coupled through Q, takes the Newton solve of control_curve.hpp.
  const bool linear = ham->closed_form() && types == 1;
  for (int t = 0; t < workers.size(); ++t) {
    conv.push_back(std::make_unique<FftConvolution>(nx, ny));
    kernel = conv.back()->add_kernel(wk);
    if (w_c != 0.0) phi_kernel = conv.back()->add_kernel(wphi);
    if (linear)
      control.push_back(std::make_unique<ControlSolver>(*conv.back(), kernel, k.w_f));
    else if (t == 0)
      curve_control.push_back(
          std::make_unique<CurveControl>(*conv.back(), kernel, k.w_f, *ham, dims, types));
  }
  fpk.set_workers(&workers);
  hjb.set_workers(&workers);
  hjb.set_hamiltonian(ham.get());
  // The plane's airframe flux under `upwind` is global Lax–Friedrichs: the FPK takes its
  // transpose, the Rusanov flux with the same speeds (transport.hpp).
  if (!ham->closed_form() && dims == 2 && s.mfg.scheme == FpkScheme::upwind)
    fpk.set_rusanov(std::abs(wind[0]) + ham->speed_cap(), std::abs(wind[1]) + ham->speed_cap());
  b0.assign(static_cast<size_t>(dims) * n, 0.0);
  b1 = b0;
  for (auto* f : {&mnew, &work[0], &work[1], &out[0], &out[1], &S, &C, &phi}) f->assign(n, 0.0);
  if (types > 1) {
    mtot.assign(n, 0.0);
    mvtot.assign(static_cast<size_t>(dims) * n, 0.0);
  }
}

void MfgState::set_initial(const std::vector<double>& m0) {
  for (Population& p : pop) {
    p.m0.resize(m0.size());
    for (size_t i = 0; i < m0.size(); ++i) p.m0[i] = p.mass * m0[i];
  }
}

double MfgState::work_bytes(int nx, int ny, int dims, int threads, bool collision, bool curve,
                            int types) {
  const double n = static_cast<double>(nx) * ny, line = std::max(nx, ny);
  // Per type: energy, a, kw, m0 and two slots of 4 scalar and 3 vector fields; b0, b1; mnew, work,
  // out, S, C, phi; with several types the totals m and m v.
  const double state = types * (4.0 + 2.0 * (4.0 + 3.0 * dims)) * n + (2.0 * dims + 8.0) * n +
                       (types > 1 ? (1.0 + dims) * n : 0.0);
  // FPK: face fluxes, keep, drift, three stages; HJB: acc, c, M, G, three stages, guesses; per
  // thread the steppers' gathered lines (2 + 6 batches of kColumnBatch lines).
  const double steppers =
      (2.0 + 1.0 + dims + 3.0 + 3.0 + dims + 3.0) * n + threads * 8.0 * kColumnBatch * line;
  // The CG vectors of each thread's ControlSolver, or one CurveControl's vectors and blocks.
  const double control = curve || types > 1 ? (8.0 * dims + 4.0) * n * types : threads * 5.0 * n;
  return 8.0 * (state + steppers + control) +
         threads * FftConvolution::bytes(nx, ny, collision ? 2 : 1);
}

int MfgState::checkpoint_stride(int nt, int requested) {
  if (requested > 0) return std::min(requested, std::max(1, nt - 1));
  if (nt <= kPlainLevels) return 1;
  return static_cast<int>(std::ceil(std::sqrt(static_cast<double>(nt))));
}

double MfgState::density_levels(int nt, int stride) {
  if (stride == 1) return nt;
  return (nt - 1) / stride + 1 + (stride - 1);
}

bool MfgState::single_velocity(const Scenario& s, int nt, bool full) {
  if (full) return false;
  switch (s.mfg.velocity_storage) {
    case VelocityStorage::single_precision:
      return true;
    case VelocityStorage::double_precision:
      return false;
    case VelocityStorage::automatic:
      break;
  }
  return nt > kPlainLevels;
}

void MfgState::allocate_fields(int stride, bool single_v) {
  checkpoint = stride;
  loaded = -1;
  single = single_v;
  const size_t values = level_values() * nt * types;
  if (single) {
    assign_huge(v32, values, 0.0f, &workers);
    for (auto* f : {&vdrift, &vcoef, &vedit}) f->assign(level_values(), 0.0);
  } else {
    assign_huge(v, values, 0.0, &workers);
  }
  kept = checkpoint == 1 ? nt : (nt - 1) / checkpoint + 1;
  assign_huge(m, static_cast<size_t>(n) * kept * types, 0.0, &workers);
  if (checkpoint > 1)
    for (Population& p : pop) assign_huge(p.block, static_cast<size_t>(n) * (checkpoint - 1), 0.0);
}

const double* MfgState::m_total(int k) {
  if (types == 1) return m_at(k, 0);
  std::copy(m_at(k, 0), m_at(k, 0) + n, mtot.begin());
  for (int j = 1; j < types; ++j) {
    const double* mj = m_at(k, j);
    for (int i = 0; i < n; ++i) mtot[i] += mj[i];
  }
  return mtot.data();
}

void MfgState::drift(int k, int j, std::vector<double>& b) {
  const double* vk = v_read(k, j, vdrift);
  run_range(cell_team(), n, [&](int i0, int i1, int) {
    for (int d = 0; d < dims; ++d)
      for (int i = d * n + i0; i < d * n + i1; ++i) b[i] = wind[d] + vk[i];
  });
}

template <class OnLevel>
void MfgState::advance(int j, int k0, int k1, OnLevel&& on_level) {
  drift(k0, j, b1);
  for (int k = k0; k < k1; ++k) {
    if (stopped()) return;
    std::swap(b0, b1);
    drift(k + 1, j, b1);
    fpk.step(mnew.data(), b0.data(), b1.data(), dt);
    on_level(k + 1, mnew.data());
  }
}

void MfgState::sample_velocity(const PolicyTable& table, const Grid& g) {
  const int table_types = std::max<int>(1, static_cast<int>(table.types.size()));
  for (int j = 0; j < types; ++j) {
    const PolicySampler sampler(table, std::min(j, table_types - 1));
    workers.range(nt, [&](int k0, int k1, int) {
      std::vector<double> vk(level_values());
      for (int k = k0; k < k1; ++k) {
        for (int i = 0; i < n; ++i) {
          const double z[2] = {g.space[0].at(dims == 2 ? i / ny : i),
                               dims == 2 ? g.space[1].at(i % ny) : 0.0};
          double vz[2] = {0.0, 0.0};
          sampler.velocity(g.time.at(k), z, vz);
          for (int d = 0; d < dims; ++d) vk[static_cast<size_t>(d) * n + i] = vz[d];
        }
        v_put(k, j, vk.data());
      }
    });
  }
}

void MfgState::fpk_sweep(double& dm, double& nm) {
  t_fpk.begin();
  auto account = [&](const double* fresh, double* stored) {
    double sum[2] = {0.0, 0.0};
    sums.run(cell_team(), n, sum, [&](size_t i0, size_t i1, double* part) {
      for (size_t i = i0; i < i1; ++i) {
        part[0] += std::abs(fresh[i] - stored[i]);
        part[1] += std::abs(fresh[i]);
        stored[i] = fresh[i];
      }
    });
    dm += sum[0];
    nm += sum[1];
  };
  loaded = -1;  // v has changed since any block was computed
  for (int j = 0; j < types; ++j) {
    const std::vector<double>& m0 = pop[j].m0;
    account(m0.data(), m_at(0, j));
    std::copy(m0.begin(), m0.end(), mnew.begin());  // the running level
    advance(j, 0, nt - 1, [&](int k, const double* mk) {
      if (k % checkpoint == 0) account(mk, m_at(k, j));
    });
  }
  t_fpk.end();
}

void MfgState::load_block(int b) {
  t_fpk.begin();
  const int k0 = b * checkpoint, k1 = std::min(k0 + checkpoint - 1, nt - 1);
  for (int j = 0; j < types; ++j) {
    std::copy(m_at(k0, j), m_at(k0, j) + n, mnew.begin());
    std::vector<double>& block = pop[j].block;
    advance(j, k0, k1, [&](int k, const double* mk) {
      std::copy(mk, mk + n, block.begin() + static_cast<std::ptrdiff_t>(k - k0 - 1) * n);
    });
  }
  loaded = b;
  t_fpk.end();
}

// S, Q, C and every population's Hamiltonian coefficients of level k from m and v (their totals
// when there are several types). Two tasks, each on its own convolution: S, phi, C = K^-1 *
// (m |v|^2) on one, Q = K^-1 * (m v) per component on the other.
void MfgState::coefficients(int k, int parity) {
  t_conv.begin();
  LevelSlot& first = pop[0].slot[parity];
  const double* mk = m_total(k);
  // One type: its own v; several: the totals m v and m |v|^2 are built below, in type order.
  const double* vk = types == 1 ? v_read(k, 0, vcoef) : nullptr;
  if (types > 1) {
    std::fill(mvtot.begin(), mvtot.end(), 0.0);
    std::fill(work[0].begin(), work[0].end(), 0.0);
    for (int j = 0; j < types; ++j) {
      const double* mj = m_at(k, j);
      const double* vj = v_read(k, j, vcoef);
      for (int i = 0; i < n; ++i) {
        double v2 = 0.0;
        for (int d = 0; d < dims; ++d) {
          const double vd = vj[static_cast<size_t>(d) * n + i];
          mvtot[static_cast<size_t>(d) * n + i] += mj[i] * vd;
          v2 += vd * vd;
        }
        work[0][i] += mj[i] * v2;
      }
    }
  }
  auto task = [&](int t, FftConvolution& cv) {
    if (t == 0) {
      cv.forward(mk);
      cv.inverse(kernel, S.data());
      if (phi_kernel >= 0) cv.inverse(phi_kernel, phi.data());
      double* w = work[0].data();
      if (types == 1) {
        if (dims == 1) {
          for (int i = 0; i < n; ++i) w[i] = mk[i] * vk[i] * vk[i];
        } else {
          for (int i = 0; i < n; ++i) w[i] = mk[i] * (vk[i] * vk[i] + vk[n + i] * vk[n + i]);
        }
      }
      cv.forward(w);
      cv.inverse(kernel, C.data());
      // Every population's coefficients from S, phi and C, on the task that made them.
      for (int j = 0; j < types; ++j) {
        LevelSlot& sl = pop[j].slot[parity];
        const Population& p = pop[j];
        for (int i = 0; i < n; ++i) {
          const double Si = S[i];
          sl.c[i] = p.energy[i] + w_f * C[i] + gust * Si + (phi_kernel >= 0 ? w_c * phi[i] : 0.0);
          sl.s2[i] = 2.0 * w_f * Si;
          sl.M[i] = p.a[i] + sl.s2[i];
        }
      }
    } else {
      double* w = work[1].data();
      for (int d = 0; d < dims; ++d) {
        double* q = first.q2.data() + static_cast<size_t>(d) * n;
        if (types == 1)
          for (int i = 0; i < n; ++i) w[i] = mk[i] * vk[d * n + i];
        else
          std::copy(mvtot.begin() + static_cast<std::ptrdiff_t>(d) * n,
                    mvtot.begin() + static_cast<std::ptrdiff_t>(d + 1) * n, w);
        cv.forward(w);
        cv.inverse(kernel, q);
        for (int i = 0; i < n; ++i) q[i] *= 2.0 * w_f;
      }
    }
  };
  if (workers.size() >= 2)
    workers.each([&](int t) {
      if (t < 2) task(t, *conv[t]);
    });
  else {
    task(0, *conv[0]);
    task(1, *conv[0]);
  }
  for (int j = 1; j < types; ++j) pop[j].slot[parity].q2 = first.q2;  // the shared interaction
  t_conv.end();
}

void MfgState::control_level(int k, int parity, bool exact, double tol, int max_it,
                             ControlResult* worst) {
  t_control.begin();
  ControlResult r[2];
  if (!curve_control.empty()) {
    // An airframe couples the components (u* points along G - p), several types the types: one
    // solve for all.
    std::vector<CurveLevel> lev(types);
    std::vector<double*> g(types);
    std::vector<const double*> warm(types);
    for (int j = 0; j < types; ++j) {
      LevelSlot& sl = pop[j].slot[parity];
      lev[j] = {m_at(k, j), pop[j].kw.data(), sl.M.data(), sl.s2.data(), sl.p.data()};
      g[j] = sl.g.data();
      warm[j] = single ? nullptr : v_at(k, j);  // the iterate's speeds start the minimisations
    }
    CurveControl& cc = *curve_control[0];
    LevelSlot& first = pop[0].slot[parity];
    cc.jacobi(lev, first.q2.data(), g.data(), warm.data());
    if (exact) {
      r[0] = r[1] = cc.solve(lev, g.data(), first.q2.data(), tol, max_it);
      for (int j = 1; j < types; ++j) pop[j].slot[parity].q2 = first.q2;
    }
  } else {
    LevelSlot& sl = pop[0].slot[parity];
    const std::vector<double>& a = pop[0].a;
    auto component = [&](int d, ControlSolver& cs) {
      const size_t o = static_cast<size_t>(d) * n;
      const ControlLevel lev{m_at(k, 0), a.data(), sl.s2.data(), sl.p.data() + o};
      cs.jacobi(lev, sl.q2.data() + o, sl.g.data() + o);
      if (exact) r[d] = cs.solve(lev, sl.g.data() + o, sl.q2.data() + o, tol, max_it);
    };
    if (dims == 2 && workers.size() >= 2)
      workers.each([&](int t) {
        if (t < 2) component(t, *control[t]);
      });
    else
      for (int d = 0; d < dims; ++d) component(d, *control[0]);
  }
  if (exact && worst)
    for (int d = 0; d < dims; ++d) {
      worst->iterations = std::max(worst->iterations, r[d].iterations);
      worst->residual = std::max(worst->residual, r[d].residual);
      worst->converged = worst->converged && r[d].converged;
    }
  t_control.end();
}

void MfgState::hjb_sweep(const std::function<void(int, int, LevelSlot&)>& on_level, int exact_every,
                         double tol, int max_it, ControlResult* worst) {
  auto exact = [exact_every](int k) { return exact_every > 0 && k % exact_every == 0; };
  auto level = [&](int k, int parity) {  // the level's types, after its control
    for (int j = 0; j < types; ++j) on_level(k, j, pop[j].slot[parity]);
  };
  // The control of level k needs p_k, which the step from k to k - 1 yields as a by-product; so
  // level k's control runs one step later (level 0's after an explicit gradient()). In the exact
  // pass the solve overwrites q2 of level k + 1 only after the steps that used it.
  for (int k = nt - 1; k >= 0; --k) {
    if (stopped()) return;
    // With checkpoints, level k's block is recomputed when the sweep enters it from above; level
    // k + 1 is then its successor's checkpoint, which stays stored.
    if (checkpoint > 1 && k % checkpoint != 0 && loaded != k / checkpoint)
      load_block(k / checkpoint);
    const int cur = k % 2, late = (k + 1) % 2;
    coefficients(k, cur);
    if (k == nt - 1) {
      for (Population& p : pop) std::fill(p.slot[cur].psi.begin(), p.slot[cur].psi.end(), 0.0);
      if (nt == 1) {  // psi(T) = 0
        for (Population& p : pop) {
          LevelSlot& sl = p.slot[cur];
          hjb.gradient(sl.psi.data(), {sl.c.data(), sl.M.data(), sl.q2.data(), p.kw.data()},
                       sl.p.data());
        }
        control_level(0, cur, exact(0), tol, max_it, worst);
        level(0, cur);
      }
      continue;
    }
    t_hjb.begin();
    for (Population& p : pop) {
      LevelSlot& c = p.slot[cur];
      LevelSlot& l = p.slot[late];
      const HamiltonianLevel early_h{c.c.data(), c.M.data(), c.q2.data(), p.kw.data()};
      const HamiltonianLevel late_h{l.c.data(), l.M.data(), l.q2.data(), p.kw.data()};
      std::copy(l.psi.begin(), l.psi.end(), c.psi.begin());
      hjb.step(c.psi.data(), late_h, early_h, dt, l.p.data());
      if (k == 0) hjb.gradient(c.psi.data(), early_h, c.p.data());
    }
    t_hjb.end();
    control_level(k + 1, late, exact(k + 1), tol, max_it, worst);
    level(k + 1, late);
    if (k == 0) {
      control_level(0, cur, exact(0), tol, max_it, worst);
      level(0, cur);
    }
  }
}

}  // namespace mfswarm::detail
