// The per-UAV channel draw of one slab, vectorised with SLEEF.
//
// Profiling the paper's flock (N = 1e5, `perf`) put ~45% of a whole step in the channel phase,
// two thirds of it in libm: sincos and log of the shadowing's Box–Muller pairs, log of the fading
// gain, exp of the SNR and log1p of the rate, one call per UAV each. Here the draws of a block of
// UAVs are made first (Philox, scalar: the counters are those of the scalar code), then those five
// functions run two lanes at a time with SLEEF's SSE2 kernels (1.0-ulp accuracy, branch-free,
// x86-64 baseline, so no CPU dispatch is needed and every machine gives the same bits), and the
// table look-ups and the LOS choice stay scalar. A UAV's result depends on its own counters only,
// never on the block or slab it falls in, so the data is identical for any thread count.
#include <emmintrin.h>
#include <sleef.h>

#include <Random123/uniform.hpp>
#include <algorithm>
#include <cmath>

#include "sim_internal.hpp"

namespace mfswarm::detail {
namespace {

constexpr int kBlock = 256;  // UAVs per block (even) [-]
constexpr double kLn2 = 0.69314718055994530942;
constexpr double kLn10Over10 = 0.23025850929940456840;  // ln(10) / 10

// (k + 1/2) / 2^32: a uniform strictly inside (0, 1).
inline double unit32(std::uint32_t k) { return (static_cast<double>(k) + 0.5) * 0x1.0p-32; }

inline std::uint64_t join(std::uint32_t hi, std::uint32_t lo) {
  return (std::uint64_t{hi} << 32) | lo;
}

}  // namespace

std::int64_t draw_channel(const StepParams& p, const Rng& rng, const UserLinks& users,
                          SwarmState& st, int i0, int i1) {
  const auto k = static_cast<std::uint32_t>(st.step);
  const bool plane = p.dims == 2;
  const bool need_ls = p.policy && p.scenario->sim.control == ControlMode::local &&
                       p.scenario->sim.local_rate == LocalRate::large_scale;
  const bool rayleigh = p.channel.fading == FadingModel::rayleigh;
  // a = P_u e^(-ln10/10 loss) / (N_0 B): the exponent's argument carries ln(P_u / (N_0 B)).
  const double log_snr0 =
      std::log(p.channel.tx_power_w / (p.channel.noise_w_per_hz * p.channel.bandwidth_hz));
  const double rate_scale = p.channel.bandwidth_hz / kLn2;
  alignas(16) double u_los[kBlock], u_fade[kBlock], ang[kBlock / 2], rad[kBlock / 2];
  alignas(16) double z[kBlock], arg[kBlock], gain[kBlock], out[kBlock];
  std::int64_t bad = 0;
  for (int b0 = i0; b0 < i1; b0 += kBlock) {
    const int b1 = std::min(i1, b0 + kBlock), len = b1 - b0, pairs = (len + 1) / 2;
    // 1. Draws: UAVs 2m and 2m + 1 share counter m (los: LOS and fading uniforms; shadowing: one
    //    Box–Muller pair, converted as Random123's boxmuller does).
    for (int q = 0; q < pairs; ++q) {
      const auto m = static_cast<std::uint32_t>((b0 >> 1) + q);
      const auto w = rng.bits(m, k, Purpose::los);
      const auto s = rng.bits(m, k, Purpose::shadowing);
      u_los[2 * q] = unit32(w[0]);
      u_los[2 * q + 1] = unit32(w[1]);
      u_fade[2 * q] = unit32(w[2]);
      u_fade[2 * q + 1] = unit32(w[3]);
      ang[q] = r123::uneg11<double>(join(s[0], s[1]));
      rad[q] = r123::u01<double>(join(s[2], s[3]));
    }
    if (pairs % 2 == 1) {  // pad the last SIMD lane
      ang[pairs] = 0.5;
      rad[pairs] = 0.5;
    }
    // 2. Box–Muller, two pairs at a time: (z_2m, z_2m+1) = sqrt(-2 ln u) (sin, cos)(pi a).
    for (int q = 0; q < pairs; q += 2) {
      const Sleef___m128d_2 sc = Sleef_sincospid2_u05sse2(_mm_load_pd(ang + q));
      const __m128d r =
          _mm_sqrt_pd(_mm_mul_pd(_mm_set1_pd(-2.0), Sleef_logd2_u10sse2(_mm_load_pd(rad + q))));
      const __m128d zs = _mm_mul_pd(sc.x, r), zc = _mm_mul_pd(sc.y, r);
      _mm_store_pd(z + 2 * q, _mm_unpacklo_pd(zs, zc));  // z_2q, z_2q+1
      _mm_store_pd(z + 2 * q + 2, _mm_unpackhi_pd(zs, zc));
    }
    // 3. The link budget on d2d, the LOS state and the loss PL + S [dB] (scalar: table look-ups).
    for (int j = 0; j < len; ++j) {
      const int i = b0 + j;
      const double dx = st.x[i] - users.x[i];
      const double d2d = plane
                             ? std::sqrt(dx * dx + (st.y[i] - users.y[i]) * (st.y[i] - users.y[i]))
                             : std::abs(dx);
      const LinkBudget lb = tabulated_budget(p, d2d);
      st.los[i] = draw_los(lb, u_los[j]) ? 1 : 0;
      arg[j] = log_snr0 - kLn10Over10 * draw_loss_db(lb, u_los[j], z[j]);
    }
    for (int j = len; j < (len + 1) / 2 * 2; ++j) {  // pad
      arg[j] = 0.0;
      u_fade[j] = 0.5;
    }
    // 4. a = e^arg, g = -ln u (Rayleigh) or 1, R = B log1p(g a) / ln 2.
    for (int j = 0; j < len; j += 2) {
      const __m128d a = Sleef_expd2_u10sse2(_mm_load_pd(arg + j));
      const __m128d g =
          rayleigh ? _mm_sub_pd(_mm_setzero_pd(), Sleef_logd2_u10sse2(_mm_load_pd(u_fade + j)))
                   : _mm_set1_pd(1.0);
      _mm_store_pd(gain + j, a);
      _mm_store_pd(out + j,
                   _mm_mul_pd(_mm_set1_pd(rate_scale), Sleef_log1pd2_u10sse2(_mm_mul_pd(g, a))));
    }
    for (int j = 0; j < len; ++j) {
      const int i = b0 + j;
      st.rate[i] = out[j];
      bad += std::isfinite(out[j]) && out[j] > 0.0 ? 0 : 1;
    }
    if (need_ls) {  // the large-scale rate, gain 1
      for (int j = 0; j < len; j += 2) {
        const __m128d r =
            _mm_mul_pd(_mm_set1_pd(rate_scale), Sleef_log1pd2_u10sse2(_mm_load_pd(gain + j)));
        _mm_store_pd(out + j, r);
      }
      for (int j = 0; j < len; ++j) st.rate_ls[b0 + j] = out[j];
    }
  }
  return bad;
}

}  // namespace mfswarm::detail
