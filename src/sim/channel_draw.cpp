// The per-UAV channel draw of one slab, vectorised with SLEEF.
//
// Profiling the paper's flock (N = 1e5, `perf`) put ~45% of a whole step in the channel phase,
// two thirds of it in libm: sincos and log of the shadowing's Box–Muller pairs, log of the fading
// gain, exp of the SNR and log1p of the rate, one call per UAV each. Here the draws of a block of
// UAVs are made first (Philox on eight counters at once, philox_block.hpp: the words of
// Rng::bits), then those five functions run over the block with SLEEF's deterministic kernels
// (vector_math.hpp: 1.0-ulp, branch-free, the same bits on SSE2, AVX and AVX-512), and the table
// look-ups and the LOS choice stay scalar. A UAV's result depends on its own counters only, never
// on the block or slab it falls in, so the data is identical for any thread count.
#include <algorithm>
#include <cmath>

#include "sim_internal.hpp"
#include "vector_math.hpp"

namespace mfswarm::detail {
namespace {

// (k + 1/2) / 2^32: a uniform strictly inside (0, 1).
inline double unit32(std::uint32_t k) { return (static_cast<double>(k) + 0.5) * 0x1.0p-32; }

}  // namespace

ChannelBlockConstants channel_block_constants(const StepParams& p) {
  ChannelBlockConstants c;
  c.need_ls = p.policy && p.scenario->sim.control == ControlMode::local &&
              p.scenario->sim.local_rate == LocalRate::large_scale;
  c.rayleigh = p.channel.fading == FadingModel::rayleigh;
  // a = P_u e^(-ln10/10 loss) / (N_0 B): the exponent's argument carries ln(P_u / (N_0 B)).
  c.log_snr0 = std::log(p.channel.tx_power_w / (p.channel.noise_w_per_hz * p.channel.bandwidth_hz));
  c.rate_scale = p.channel.bandwidth_hz / kLn2;
  c.isa = best_vec_isa();
  return c;
}

void draw_link_uniforms(PhiloxBlock& los, int b0, int len, double* u_los, double* u_fade) {
  alignas(64) std::uint32_t w0[kChannelBlock / 2], w1[kChannelBlock / 2], w2[kChannelBlock / 2],
      w3[kChannelBlock / 2];
  const int pairs = (len + 1) / 2;
  los.first = static_cast<std::uint32_t>(b0 >> 1);
  philox_block(los, pairs, w0, w1, w2, w3);
  for (int q = 0; q < pairs; ++q) {
    if (u_los) {
      u_los[2 * q] = unit32(w0[q]);
      u_los[2 * q + 1] = unit32(w1[q]);
    }
    u_fade[2 * q] = unit32(w2[q]);
    u_fade[2 * q + 1] = unit32(w3[q]);
  }
}

std::int64_t block_rates(const ChannelBlockConstants& c, SwarmState& st, int b0, int len,
                         const double* u_fade, const double* arg) {
  alignas(64) double gain[kChannelBlock], out[kChannelBlock];
  // a = e^arg, g = -ln u (Rayleigh) or 1, R = B log1p(g a) / ln 2.
  vec_exp(arg, gain, len, c.isa);
  if (c.rayleigh) {
    vec_log(u_fade, out, len, c.isa);
    for (int j = 0; j < len; ++j) out[j] = (0.0 - out[j]) * gain[j];
  } else {
    for (int j = 0; j < len; ++j) out[j] = gain[j];
  }
  vec_log1p(out, out, len, c.isa);
  std::int64_t bad = 0;
  for (int j = 0; j < len; ++j) {
    const int i = b0 + j;
    const double r = c.rate_scale * out[j];
    st.rate[i] = r;
    bad += std::isfinite(r) && r > 0.0 ? 0 : 1;
  }
  if (c.need_ls) {  // the large-scale rate, gain 1
    vec_log1p(gain, out, len, c.isa);
    for (int j = 0; j < len; ++j) st.rate_ls[b0 + j] = c.rate_scale * out[j];
  }
  return bad;
}

std::int64_t draw_channel(const StepParams& p, const Rng& rng, const UserLinks& users,
                          SwarmState& st, int i0, int i1) {
  constexpr int kBlock = kChannelBlock;
  const auto k = static_cast<std::uint32_t>(st.step);
  const bool plane = p.dims == 2;
  const ChannelBlockConstants c = channel_block_constants(p);
  alignas(64) double u_los[kBlock], u_fade[kBlock], z[kBlock], arg[kBlock];
  PhiloxBlock los = philox_block_of(rng, k, Purpose::los);
  const int last = link_table_last(p);
  const LoiterState lo = loiter_at(p, st.step);
  std::int64_t bad = 0;
  for (int b0 = i0; b0 < i1; b0 += kBlock) {
    const int len = std::min(i1, b0 + kBlock) - b0;
    // 1. Draws: UAVs 2m and 2m + 1 share counter m (los: LOS and fading uniforms; shadowing: one
    //    Box–Muller pair).
    draw_link_uniforms(los, b0, len, u_los, u_fade);
    draw_normals(rng, k, Purpose::shadowing, static_cast<std::uint32_t>(b0 >> 1), (len + 1) / 2, z);
    // 2. The link budget on d2d, the LOS state and the loss PL + S [dB] (scalar: table look-ups,
    //    all three functions inline). A loiter moves every UAV by the common offset (ox, oy) from
    //    its centre, on the line off it by oy.
    if (p.loiter.active()) {
      for (int j = 0; j < len; ++j) {
        const int i = b0 + j;
        const double dx = st.x[i] + lo.ox - users.x[i];
        const double dy = (plane ? st.y[i] : 0.0) + lo.oy - users.y[i];
        const LinkBudget lb = tabulated_budget(p, last, std::sqrt(dx * dx + dy * dy));
        st.los[i] = draw_los(lb, u_los[j]) ? 1 : 0;
        arg[j] = c.log_snr0 - kLn10Over10 * draw_loss_db(lb, u_los[j], z[j]);
      }
    } else {
      for (int j = 0; j < len; ++j) {
        const int i = b0 + j;
        const double dx = st.x[i] - users.x[i];
        const double d2d =
            plane ? std::sqrt(dx * dx + (st.y[i] - users.y[i]) * (st.y[i] - users.y[i]))
                  : std::abs(dx);
        const LinkBudget lb = tabulated_budget(p, last, d2d);
        st.los[i] = draw_los(lb, u_los[j]) ? 1 : 0;
        arg[j] = c.log_snr0 - kLn10Over10 * draw_loss_db(lb, u_los[j], z[j]);
      }
    }
    // 3. The rates.
    bad += block_rates(c, st, b0, len, u_fade, arg);
  }
  return bad;
}

}  // namespace mfswarm::detail
