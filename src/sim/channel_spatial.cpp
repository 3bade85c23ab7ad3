// The per-UAV channel draw of one slab under `channel.consistency: spatial` (docs/model.md
// section 9, "Spatially consistent channel"). Each link carries two N(0,1) latents, g for its LOS
// state and z for its shadowing, AR(1) over the horizontal distance Delta its UAV moved since the
// last draw: x' = rho x + sqrt(1 - rho^2) xi, rho = exp(-Delta / d_corr) (3GPP TR 38.901 7.4.4,
// 7.6.3.3). LOS when Phi(g) < P_LOS(d2D), i.e. g < Phi^-1(P_LOS) (tabulated, StepParams); S =
// sigma z [dB], z with the correlation distance of the new state. The fading stays a fresh draw
// each step, from the same stream as `independent`. At step 0 both latents are drawn from their
// stationary law (Delta = inf, rho = 0). Vectorised as channel_draw.cpp; a UAV's result depends
// on its own counters and latents only, so the data is identical for any thread count.
#include <algorithm>
#include <cmath>
#include <limits>

#include "mfswarm/core/units.hpp"
#include "sim_internal.hpp"

namespace mfswarm {

CorrelationDistances correlation_distances(ChannelScenario scenario) {
  // [m]: shadowing LOS / NLOS (TR 38.901 Table 7.5-6), LOS state (Table 7.6.3.1-2).
  switch (scenario) {
    case ChannelScenario::umi_av:
      return {10.0, 13.0, 50.0};
    case ChannelScenario::uma_av:
      return {37.0, 50.0, 50.0};
    case ChannelScenario::rma_av:
      return {37.0, 120.0, 60.0};
  }
  return {};  // not reached: every scenario has its case
}

}  // namespace mfswarm

namespace mfswarm::detail {

double normal_quantile(double p) {
  // Acklam's rational start (relative error < 1.2e-9), then two Halley steps on
  // Phi(x) = erfc(-x / sqrt 2) / 2: full double precision.
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                 -2.759285104469687e+02, 1.383577518672690e+02,
                                 -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                 -1.556989798598866e+02, 6.680131188771972e+01,
                                 -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                 -2.400758277161838e+00, -2.549732539343734e+00,
                                 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                                 2.445134137142996e+00, 3.754408661907416e+00};
  constexpr double kLow = 0.02425;
  const double lo = 0.5 * std::erfc(kLatentBound / std::sqrt(2.0));  // Phi(-bound)
  if (!(p > lo)) return -kLatentBound;
  if (!(p < 1.0 - lo)) return kLatentBound;
  auto tail = [&](double q) {  // x(p) for p < kLow, from q = sqrt(-2 ln p)
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  };
  double x;
  if (p < kLow) {
    x = tail(std::sqrt(-2.0 * std::log(p)));
  } else if (p > 1.0 - kLow) {
    x = -tail(std::sqrt(-2.0 * std::log1p(-p)));
  } else {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  }
  for (int it = 0; it < 2; ++it) {
    // the error of Phi(x) from the nearer tail, to keep its relative precision
    const double e = x < 0.0 ? 0.5 * std::erfc(-x / std::sqrt(2.0)) - p
                             : (1.0 - p) - 0.5 * std::erfc(x / std::sqrt(2.0));
    const double u = e * std::sqrt(2.0 * kPi) * std::exp(0.5 * x * x);
    x -= u / (1.0 + 0.5 * x * u);
  }
  return std::clamp(x, -kLatentBound, kLatentBound);
}

std::int64_t draw_channel_spatial(const StepParams& p, const Rng& rng, const UserLinks& users,
                                  SwarmState& st, int i0, int i1) {
  constexpr int kBlock = kChannelBlock;
  const auto k = static_cast<std::uint32_t>(st.step);
  const bool plane = p.dims == 2;
  const ChannelBlockConstants c = channel_block_constants(p);
  alignas(64) double u_fade[kBlock], xi[2 * kBlock], d2d[kBlock], delta[kBlock];
  alignas(64) double rho[kBlock], pl[kBlock], sigma[kBlock], arg[kBlock];
  // The swarm's arrays do not overlap (one vector each); saying so lets the loops vectorise.
  double* __restrict x = st.x.data();
  double* __restrict y = st.y.data();
  double* __restrict at_x = st.at_x.data();
  double* __restrict at_y = st.at_y.data();
  double* __restrict g_of = st.los_latent.data();
  double* __restrict z_of = st.shadow_latent.data();
  const double* __restrict ux = users.x.data();
  const double* __restrict uy = users.y.data();
  std::uint8_t* __restrict los_of = st.los.data();
  const double* __restrict q_of = p.los_quantile.data();
  const double* __restrict table = p.link_table.data();
  const double step = p.link_step, inv_los = p.inv_corr_shadow_los;
  const double inv_nlos = p.inv_corr_shadow_nlos, inv_state = p.inv_corr_los_state;
  const double sigma_los = p.sigma_los_db, sigma_nlos = p.sigma_nlos_db;
  const int last = link_table_last(p);
  const double inf = std::numeric_limits<double>::infinity();
  PhiloxBlock los = philox_block_of(rng, k, Purpose::los);
  const LoiterState lo = loiter_at(p, st.step);
  const bool lo_on = p.loiter.active();
  std::int64_t bad = 0;
  for (int b0 = i0; b0 < i1; b0 += kBlock) {
    const int len = std::min(i1, b0 + kBlock) - b0;
    // 1. Draws: the fading uniforms as `independent` has them; the innovations of g and z, one
    //    Box–Muller pair per UAV (UAVs 2m and 2m + 1 share counter m).
    draw_link_uniforms(los, b0, len, nullptr, u_fade);
    draw_normals32(rng, k, Purpose::channel_latent, static_cast<std::uint32_t>(b0 >> 1),
                   (len + 1) / 2, xi);
    // 2. d2D and the distance moved since the last draw [m] (infinite at step 0); under a loiter
    //    from the actual position, the centre plus the common offset (on the line off it in y).
    if (lo_on) {
      for (int j = 0; j < len; ++j) {
        const int i = b0 + j;
        const double ax = x[i] + lo.ox, ay = (plane ? y[i] : 0.0) + lo.oy;
        const double dx = ax - ux[i], dy = ay - uy[i];
        const double mx = ax - at_x[i], my = ay - at_y[i];
        d2d[j] = std::sqrt(dx * dx + dy * dy);
        delta[j] = std::sqrt(mx * mx + my * my);
        at_x[i] = ax;
        at_y[i] = ay;
      }
    } else if (plane) {
      for (int j = 0; j < len; ++j) {
        const int i = b0 + j;
        const double dx = x[i] - ux[i], dy = y[i] - uy[i];
        const double mx = x[i] - at_x[i], my = y[i] - at_y[i];
        d2d[j] = std::sqrt(dx * dx + dy * dy);
        delta[j] = std::sqrt(mx * mx + my * my);
        at_x[i] = x[i];
        at_y[i] = y[i];
      }
    } else {
      for (int j = 0; j < len; ++j) {
        const int i = b0 + j;
        d2d[j] = std::abs(x[i] - ux[i]);
        delta[j] = std::abs(x[i] - at_x[i]);
        at_x[i] = x[i];
      }
    }
    if (k == 0)
      for (int j = 0; j < len; ++j) delta[j] = inf;
    for (int j = 0; j < len; ++j) arg[j] = -delta[j] * inv_state;
    vec_exp(arg, rho, len, c.isa);
    // 3. g' = rho g + sqrt(1 - rho^2) xi; LOS when g' < Phi^-1(P_LOS(d2D)); the state's path
    //    loss, shadowing std and correlation distance.
    for (int j = 0; j < len; ++j) {
      const int i = b0 + j;
      g_of[i] = rho[j] * g_of[i] + std::sqrt(1.0 - rho[j] * rho[j]) * xi[2 * j];
    }
    for (int j = 0; j < len; ++j) {
      int n = 0;
      double w = 0.0;
      link_node(d2d[j], step, last, n, w);
      const double* t = table + 3 * n;
      const bool is_los = g_of[b0 + j] < q_of[n] + w * (q_of[n + 1] - q_of[n]);
      los_of[b0 + j] = is_los ? 1 : 0;
      pl[j] = is_los ? t[0] + w * (t[3] - t[0]) : t[1] + w * (t[4] - t[1]);
      sigma[j] = is_los ? sigma_los : sigma_nlos;
      arg[j] = -delta[j] * (is_los ? inv_los : inv_nlos);
    }
    vec_exp(arg, rho, len, c.isa);
    // 4. z' as g', the loss PL + sigma z' [dB] and the rates.
    for (int j = 0; j < len; ++j) {
      const int i = b0 + j;
      const double z = rho[j] * z_of[i] + std::sqrt(1.0 - rho[j] * rho[j]) * xi[2 * j + 1];
      z_of[i] = z;
      arg[j] = c.log_snr0 - kLn10Over10 * (pl[j] + sigma[j] * z);
    }
    bad += block_rates(c, st, b0, len, u_fade, arg);
  }
  return bad;
}

}  // namespace mfswarm::detail
