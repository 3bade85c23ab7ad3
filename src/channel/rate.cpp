// Rates: the instantaneous rate, its means over fading, shadowing and the LOS state, and the
// per-step draws of the simulator.
#include <cmath>

#include "mfswarm/channel/channel.hpp"
#include "mfswarm/channel/special.hpp"

namespace mfswarm {
namespace {
constexpr double kLn2 = 0.69314718055994530942;
constexpr double kLn10Over10 = 0.23025850929940456840;  // ln(10) / 10
}  // namespace

// a = P_u 10^(-loss/10) / (N_0 B).
double mean_snr(const ChannelParams& c, double loss_db) {
  return c.tx_power_w * std::exp(-kLn10Over10 * loss_db) / (c.noise_w_per_hz * c.bandwidth_hz);
}

// R = B log2(1 + g a) = B log1p(g a) / ln 2.
double link_rate(const ChannelParams& c, double loss_db, double gain) {
  return c.bandwidth_hz * std::log1p(gain * mean_snr(c, loss_db)) / kLn2;
}

// Rayleigh: E[ln(1 + a g)] with g ~ Exp(1) is, integrating by parts,
// int_0^inf a e^(-g) / (1 + a g) dg = e^(1/a) E1(1/a); for a -> 0 it tends to a (the weak-link
// limit, handled by the scaled E1 without overflow).
double faded_rate(const ChannelParams& c, double loss_db) {
  const double a = mean_snr(c, loss_db);
  if (c.fading == FadingModel::none) return c.bandwidth_hz * std::log1p(a) / kLn2;
  if (!(a > 0.0)) return 0.0;
  return c.bandwidth_hz * expint_e1_scaled(1.0 / a) / kLn2;
}

// E_S[faded_rate(PL + S)], S = sigma Z, Z ~ N(0, 1): sum_i w_i faded_rate(PL + sigma z_i).
double shadowed_rate(const ChannelParams& c, double pl_db, double sigma_db) {
  if (sigma_db == 0.0) return faded_rate(c, pl_db);
  const QuadratureRule q = gauss_hermite_normal(c.hermite_nodes);
  double sum = 0.0;
  for (int i = 0; i < q.n; ++i) sum += q.w[i] * faded_rate(c, pl_db + sigma_db * q.x[i]);
  return sum;
}

// E[R] = P_LOS E[R | LOS] + (1 - P_LOS) E[R | NLOS]; a state of probability 0 is skipped.
double expected_rate(const ChannelParams& c, const LinkBudget& b) {
  double r = 0.0;
  if (b.p_los > 0.0) r += b.p_los * shadowed_rate(c, b.pl_los_db, b.sigma_los_db);
  if (b.p_los < 1.0) r += (1.0 - b.p_los) * shadowed_rate(c, b.pl_nlos_db, b.sigma_nlos_db);
  return r;
}

double expected_rate(const ChannelParams& c, double d2d) {
  return expected_rate(c, link_budget(c, d2d));
}

// -ln u ~ Exp(1) for u ~ U(0, 1].
double fading_gain(const ChannelParams& c, double u_fade) {
  return c.fading == FadingModel::rayleigh ? -std::log(u_fade) : 1.0;
}

double draw_rate(const ChannelParams& c, const LinkBudget& b, double u_los, double z_shadow,
                 double u_fade) {
  return link_rate(c, draw_loss_db(b, u_los, z_shadow), fading_gain(c, u_fade));
}

}  // namespace mfswarm
