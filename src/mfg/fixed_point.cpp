#include "mfswarm/mfg/fixed_point.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "mfswarm/core/units.hpp"
#include "mfswarm/mfg/anderson.hpp"
#include "mfswarm/mfg/collision.hpp"
#include "mfswarm/mfg/control.hpp"
#include "mfswarm/mfg/convolution.hpp"
#include "mfswarm/mfg/transport.hpp"

namespace mfswarm {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kMinMixing = 0.1;  // smallest adapted Anderson mixing [-] (MODEL.md section 7)

// Accumulates one phase's time locally; added to the Profile once per solve.
struct PhaseClock {
  double seconds = 0.0;
  long calls = 0;
  Clock::time_point start;
  void begin() { start = Clock::now(); }
  void end() {
    seconds += std::chrono::duration<double>(Clock::now() - start).count();
    ++calls;
  }
};

// Everything one solve owns: the model constants, operators, fields and scratch.
struct MfgState {
  // Model on the grid.
  int n = 0, nt = 0;
  double dt = 0.0, wind = 0.0, w_f = 0.0, w_c = 0.0, gust = 0.0;
  std::vector<double> energy;  // w_e (P_u + a_e) / Rbar' [cost] (n)
  std::vector<double> a;       // a_m w_e / Rbar' [cost*s^2/m^2] (n)
  std::vector<double> m0;      // initial cell averages [1/m] (n)
  // Fields (nt x n, row-major in time).
  std::vector<double> v, fv;  // control iterate and its image F(v) [m/s]
  std::vector<double> m, psi, p, q2, s2;
  // Per-level scratch: two levels of c and M (late, early), drift, convolution outputs (n).
  std::vector<double> c[2], M[2], b0, b1, work, conv_out, phi;
  FftConvolution conv;
  int kernel = 0, phi_kernel = -1;  // FFT kernel ids: 1/K, and phi for `collision`
  FpkStepper fpk;
  HjbStepper hjb;
  ControlSolver control;
  PhaseClock t_fpk, t_hjb, t_conv, t_control;

  MfgState(const Scenario& s, const Grid& g, double nu)
      : n(g.cells()),
        nt(g.time.size),
        conv(g.cells()),
        kernel(conv.add_kernel(interaction_weights(g.cells(), g.dx(), s.mfg.gamma, s.mfg.beta))),
        fpk(s.mfg.scheme, g.cells(), g.dx(), nu),
        hjb(s.mfg.scheme, g.cells(), g.dx(), nu, s.wind.mean_x),
        control(conv, kernel, s.costs.w_f) {}

  double* row(std::vector<double>& f, int k) { return f.data() + static_cast<size_t>(k) * n; }

  void fpk_sweep(const std::vector<double>& vel) {
    t_fpk.begin();
    std::copy(m0.begin(), m0.end(), m.begin());
    for (int i = 0; i < n; ++i) b1[i] = wind + vel[i];
    for (int k = 0; k + 1 < nt; ++k) {
      std::swap(b0, b1);
      const double* vk1 = vel.data() + static_cast<size_t>(k + 1) * n;
      for (int i = 0; i < n; ++i) b1[i] = wind + vk1[i];
      double* mk1 = row(m, k + 1);
      std::copy(row(m, k), row(m, k) + n, mk1);
      fpk.step(mk1, b0.data(), b1.data(), dt);
    }
    t_fpk.end();
  }

  // S, Q, C and the Hamiltonian coefficients of level k from m and vel; into slot `sl`.
  void coefficients(const std::vector<double>& vel, int k, int sl) {
    t_conv.begin();
    const double* mk = row(m, k);
    const double* vk = vel.data() + static_cast<size_t>(k) * n;
    double* sk = row(s2, k);
    double* qk = row(q2, k);
    conv.forward(mk);
    conv.inverse(kernel, sk);  // S
    if (phi_kernel >= 0) conv.inverse(phi_kernel, phi.data());
    for (int i = 0; i < n; ++i) work[i] = mk[i] * vk[i];
    conv.forward(work.data());
    conv.inverse(kernel, qk);  // Q
    for (int i = 0; i < n; ++i) work[i] *= vk[i];
    conv.forward(work.data());
    conv.inverse(kernel, conv_out.data());  // C = K^-1 * (m v^2)
    for (int i = 0; i < n; ++i) {
      const double S = sk[i];
      c[sl][i] = energy[i] + w_f * conv_out[i] + gust * S + (phi_kernel >= 0 ? w_c * phi[i] : 0.0);
      sk[i] = 2.0 * w_f * S;
      qk[i] *= 2.0 * w_f;
      M[sl][i] = a[i] + sk[i];
    }
    t_conv.end();
  }

  // Backward sweep; fills psi, p, s2, q2 and the image fv (one Jacobi sweep per level).
  void hjb_sweep(const std::vector<double>& vel) {
    // The control of level k needs p_k, which the step from k to k - 1 yields as a by-product;
    // so level k's control runs one step later (level 0's after an explicit gradient()).
    auto control_level = [&](int k) {
      t_control.begin();
      const ControlLevel lev{row(m, k), a.data(), row(s2, k), row(p, k)};
      control.jacobi(lev, row(q2, k), row(fv, k));
      t_control.end();
    };
    for (int k = nt - 1; k >= 0; --k) {
      const int sl = k % 2;
      coefficients(vel, k, sl);
      const HamiltonianLevel early{c[sl].data(), M[sl].data(), row(q2, k)};
      double* pk = row(psi, k);
      if (k == nt - 1) {
        std::fill(pk, pk + n, 0.0);  // psi(T) = 0
        continue;
      }
      t_hjb.begin();
      const HamiltonianLevel late{c[1 - sl].data(), M[1 - sl].data(), row(q2, k + 1)};
      std::copy(row(psi, k + 1), row(psi, k + 1) + n, pk);
      hjb.step(pk, late, early, dt, row(p, k + 1));
      if (k == 0) hjb.gradient(pk, early, row(p, 0));
      t_hjb.end();
      control_level(k + 1);
      if (k == 0) control_level(0);
    }
  }

  // The control equation solved by deflated CG at every level for the stored m, p and S, from
  // the warm start in fv; fv and q2 receive the solution and its 2 w_f Q.
  ControlResult exact_controls(double tol, int max_it) {
    ControlResult worst;
    worst.converged = true;
    t_control.begin();
    for (int k = 0; k < nt; ++k) {
      const ControlLevel lev{row(m, k), a.data(), row(s2, k), row(p, k)};
      const ControlResult r = control.solve(lev, row(fv, k), row(q2, k), tol, max_it);
      worst.iterations = std::max(worst.iterations, r.iterations);
      worst.residual = std::max(worst.residual, r.residual);
      worst.converged = worst.converged && r.converged;
    }
    t_control.end();
    return worst;
  }
};

bool all_finite(const std::vector<double>& f) {
  for (double x : f)
    if (!std::isfinite(x)) return false;
  return true;
}

}  // namespace

std::vector<double> initial_density(const Scenario& s, const Grid& g) {
  const UniformAxis& x = g.space[0];
  const int n = x.size;
  std::vector<double> m(n);
  const double mu = s.initial.mean_x, sd = s.initial.std;
  double mass = 0.0;
  for (int i = 0; i < n; ++i) {
    const double lo = x.at(i) - 0.5 * x.step, hi = x.at(i) + 0.5 * x.step;
    // Cell average of N(mu, sd^2): (Phi(hi) - Phi(lo)) / dx.
    m[i] = 0.5 *
           (std::erf((hi - mu) / (sd * std::sqrt(2.0))) -
            std::erf((lo - mu) / (sd * std::sqrt(2.0)))) /
           x.step;
    mass += m[i] * x.step;
  }
  for (double& v : m) v /= mass;
  return m;
}

PolicyTable solve_mfg_on_grid(const Scenario& s, const Grid& g, const std::vector<double>& rate,
                              const SolveOptions& options) {
  const auto t_start = Clock::now();
  const Costs& k = s.costs;
  const bool flock_limit = k.w_e == 0.0 && k.baseline == BaselineSelection::flock;
  const double w_e = flock_limit ? kFlockLimitWe : k.w_e;
  const double nu = position_diffusion(s);

  MfgState st(s, g, nu);
  const int n = st.n, nt = st.nt;
  const size_t total = static_cast<size_t>(n) * nt;
  st.dt = g.dt();
  st.wind = s.wind.mean_x;
  st.w_f = k.w_f;
  st.w_c = k.congestion == Congestion::collision ? k.w_c : 0.0;
  // gust: independent OU gusts give E|u_i - u_j|^2 = 2 Var(u) = sigma_u^2 / theta, less the
  // shared part of the noise.
  st.gust = k.congestion == Congestion::gust ? k.w_f * s.wind.sigma_u * s.wind.sigma_u /
                                                   s.wind.theta * (1.0 - s.wind.common_share)
                                             : 0.0;
  const double power = dbm_to_watt(s.channel.tx_power_dbm) + k.a_e;  // [W]
  st.energy.resize(n);
  st.a.resize(n);
  for (int i = 0; i < n; ++i) {
    const double r = rate[i] / k.rate_unit;  // Rbar in rate units
    st.energy[i] = w_e * power / r;
    st.a[i] = k.a_m * w_e / r;
  }
  st.m0 = initial_density(s, g);
  for (auto* f : {&st.v, &st.fv, &st.m, &st.psi, &st.p, &st.q2, &st.s2}) f->assign(total, 0.0);
  for (auto* f :
       {&st.c[0], &st.c[1], &st.M[0], &st.M[1], &st.b0, &st.b1, &st.work, &st.conv_out, &st.phi})
    f->assign(n, 0.0);
  if (st.w_c != 0.0)
    st.phi_kernel = st.conv.add_kernel(gaussian_weights(n, g.dx(), k.collision_width));

  PolicyTable t;
  SolveReport& rep = t.report;
  rep.initial_guess =
      "v = 0 at every (t, x): the swarm drifts with the wind; m = the FPK "
      "solution of that drift";
  if (const std::vector<double>* warm = options.initial_velocity) {
    if (warm->size() == total && all_finite(*warm)) {
      st.v = *warm;
      rep.initial_guess =
          "warm start: v = the control of a previous solve (SolveOptions::initial_velocity)";
    } else {
      rep.initial_guess += " (the warm start did not match the grid and was not used)";
    }
  }
  if (flock_limit)
    rep.initial_guess +=
        "; w_e = 0 with baseline flock is solved as the limit w_e -> 0+ at w_e = " +
        std::to_string(kFlockLimitWe);
  const bool anderson = s.mfg.iteration == Iteration::anderson;
  Anderson mixer(static_cast<int>(total), anderson ? s.mfg.anderson_window : 0,
                 anderson ? s.mfg.anderson_mixing : s.mfg.damping);
  std::vector<double> m_prev(total, 0.0);
  // Anderson's mixing starts at mfg.anderson_mixing and is halved (with the history cleared)
  // whenever the velocity residual grows, down to 0.1: full steps where they work, the small
  // steps that MODEL.md found to converge where the couplings make the map stiff. A start at or
  // below 0.1 is kept fixed.
  const bool adapt = anderson;
  double res_v_prev = 0.0;
  const double floor = 1e-12 * std::sqrt(static_cast<double>(total));  // [m/s], for v = 0 cases
  rep.status = SolveStatus::not_converged;
  for (int it = 1; it <= s.mfg.max_iterations; ++it) {
    st.fpk_sweep(st.v);
    st.hjb_sweep(st.v);
    double dv = 0.0, nv = 0.0, dm = 0.0, nm = 0.0;
    for (size_t i = 0; i < total; ++i) {
      dv += (st.fv[i] - st.v[i]) * (st.fv[i] - st.v[i]);
      nv += st.fv[i] * st.fv[i];
      dm += std::abs(st.m[i] - m_prev[i]);
      nm += std::abs(st.m[i]);
    }
    const double res_v = dv == 0.0 ? 0.0 : std::sqrt(dv) / std::max(std::sqrt(nv), floor);
    const double res_m = it == 1 ? 1.0 : dm / nm;
    rep.iterations = it;
    rep.residual_density.push_back(res_m);
    rep.residual_velocity.push_back(res_v);
    if (options.progress) options.progress(it, res_m, res_v);
    if (!std::isfinite(res_v) || !std::isfinite(res_m)) {
      rep.status = SolveStatus::diverged;
      break;
    }
    if (res_v <= s.mfg.tolerance && res_m <= s.mfg.tolerance) {
      rep.status = SolveStatus::converged;
      break;
    }
    std::copy(st.m.begin(), st.m.end(), m_prev.begin());
    if (adapt && it > 1 && res_v > res_v_prev && mixer.mixing() > kMinMixing) {
      // The step overshot: halve it (not below MODEL.md's 0.1) and forget the history.
      mixer.set_mixing(std::max(0.5 * mixer.mixing(), kMinMixing));
      mixer.restart();
    }
    res_v_prev = res_v;
    mixer.update(st.v, st.fv);
  }

  // Final pass: the control equation solved exactly at every level of the last evaluation
  // (its m, psi and S); the table holds that v and its Q.
  if (rep.status != SolveStatus::diverged) {
    const ControlResult r =
        st.exact_controls(s.mfg.control_tolerance, s.mfg.control_max_iterations);
    rep.control_residual = r.residual;
    rep.control_iterations = r.iterations;
    if (!all_finite(st.fv) || !all_finite(st.m)) rep.status = SolveStatus::diverged;
  }

  t.dims = 1;
  t.time = g.time;
  t.space = g.space;
  t.velocity = std::move(st.fv);
  t.grad_psi = std::move(st.p);
  t.flock_q = std::move(st.q2);
  t.flock_s = std::move(st.s2);
  t.value = std::move(st.psi);
  t.expected_rate = rate;
  t.collision_fraction.resize(nt);
  for (int j = 0; j < nt; ++j)
    t.collision_fraction[j] = collision_fraction(st.m.data() + static_cast<size_t>(j) * n, n,
                                                 g.dx(), s.geometry.safety_distance);
  t.density = std::move(st.m);
  t.a_m = k.a_m;
  t.w_e = w_e;
  t.rate_unit = k.rate_unit;
  rep.profile.add("hjb", st.t_hjb.seconds, st.t_hjb.calls);
  rep.profile.add("fpk", st.t_fpk.seconds, st.t_fpk.calls);
  rep.profile.add("control", st.t_control.seconds, st.t_control.calls);
  rep.profile.add("convolution", st.t_conv.seconds, st.t_conv.calls);
  rep.seconds = std::chrono::duration<double>(Clock::now() - t_start).count();
  return t;
}

}  // namespace mfswarm
