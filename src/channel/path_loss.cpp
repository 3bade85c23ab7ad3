// The formulas of each ChannelScenario, in one place: path losses, LOS probability and shadowing
// stds. 3GPP TR 36.777 Annex B, Tables B-1 and B-2 (docs/model.md section 4); the validity ranges
// are channel_validity() (scenario.hpp). A new scenario adds one case to the switch below.
#include <algorithm>
#include <cmath>

#include "mfswarm/channel/channel.hpp"
#include "mfswarm/core/units.hpp"

namespace mfswarm {
namespace {

// Table B-1's LOS probability beyond the height where it is 1: 1 for d2D <= d1, else
// d1/d2D + exp(-d2D/p1) (1 - d1/d2D) [-].
double los_probability(double d2d, double d1, double p1) {
  return d2d <= d1 ? 1.0 : d1 / d2d + std::exp(-d2d / p1) * (1.0 - d1 / d2d);
}

// d2D and d3D of a link; the stds of `3gpp` shadowing (los, nlos [dB]) or the paper's one sigma.
LinkBudget geometry(const ChannelParams& c, double d2d, double sigma_los, double sigma_nlos) {
  LinkBudget b;
  const double dh = c.altitude - c.user_height;
  b.d2d = d2d;
  b.d3d = std::sqrt(d2d * d2d + dh * dh);
  if (c.shadowing == ShadowingModel::tgpp) {
    b.sigma_los_db = sigma_los;
    b.sigma_nlos_db = sigma_nlos;
  } else {
    b.sigma_los_db = b.sigma_nlos_db = c.shadow_sigma_db;
  }
  return b;
}

// 20 log10(40 pi fc / 3): free space at d3D = 1 m [dB].
double free_space_1m(double fc) { return 20.0 * std::log10(40.0 * kPi * fc / 3.0); }

// UMi-AV. fc [GHz], distances [m], log10 h with h the UAV height.
//   PL_FS   = 20 log10(40 pi d3D fc / 3)
//   PL_LOS  = max(PL_FS, 30.9 + (22.25 - 0.5 log10 h) log10 d3D + 20 log10 fc)
//   PL_NLOS = max(PL_LOS, 32.4 + (43.2 - 7.6 log10 h) log10 d3D + 20 log10 fc)
//   P_LOS   = 1 for d2D <= d1, else d1/d2D + exp(-d2D/p1) (1 - d1/d2D),
//             d1 = max(294.05 log10 h - 432.94, 18), p1 = 233.98 log10 h - 0.95
//   sigma   : `paper` one sigma for both states; `3gpp` LOS max(5 exp(-0.01 h), 2), NLOS 8 [dB]
LinkBudget umi_av(const ChannelParams& c, double d2d) {
  const double h = c.altitude;
  LinkBudget b = geometry(c, d2d, std::max(5.0 * std::exp(-0.01 * h), 2.0), 8.0);
  const double lh = std::log10(h);
  const double lf = 20.0 * std::log10(c.carrier_ghz);
  const double ld = std::log10(b.d3d);
  const double pl_fs = 20.0 * std::log10(40.0 * kPi * b.d3d * c.carrier_ghz / 3.0);
  b.pl_los_db = std::max(pl_fs, 30.9 + (22.25 - 0.5 * lh) * ld + lf);
  b.pl_nlos_db = std::max(b.pl_los_db, 32.4 + (43.2 - 7.6 * lh) * ld + lf);
  b.p_los = los_probability(d2d, std::max(294.05 * lh - 432.94, 18.0), 233.98 * lh - 0.95);
  return b;
}

// UMa-AV.
//   PL_LOS  = 28.0 + 22 log10 d3D + 20 log10 fc
//   PL_NLOS = -17.5 + (46 - 7 log10 h) log10 d3D + 20 log10(40 pi fc / 3)   (no max with LOS)
//   P_LOS   = 1 for h > 100 m; else as UMi-AV with d1 = max(460 log10 h - 700, 18),
//             p1 = 4300 log10 h - 3800
//   sigma   : `3gpp` LOS 4.64 exp(-0.0066 h), NLOS 6 [dB]
LinkBudget uma_av(const ChannelParams& c, double d2d) {
  const double h = c.altitude;
  LinkBudget b = geometry(c, d2d, 4.64 * std::exp(-0.0066 * h), 6.0);
  const double lh = std::log10(h);
  const double ld = std::log10(b.d3d);
  b.pl_los_db = 28.0 + 22.0 * ld + 20.0 * std::log10(c.carrier_ghz);
  b.pl_nlos_db = -17.5 + (46.0 - 7.0 * lh) * ld + free_space_1m(c.carrier_ghz);
  b.p_los = h > 100.0
                ? 1.0
                : los_probability(d2d, std::max(460.0 * lh - 700.0, 18.0), 4300.0 * lh - 3800.0);
  return b;
}

// RMa-AV.
//   PL_LOS  = max(23.9 - 1.8 log10 h, 20) log10 d3D + 20 log10(40 pi fc / 3)
//   PL_NLOS = max(PL_LOS, -12 + (35 - 5.3 log10 h) log10 d3D + 20 log10(40 pi fc / 3))
//   P_LOS   = 1 for h > 40 m; else as UMi-AV with d1 = max(1350.8 log10 h - 1602, 18),
//             p1 = max(15021 log10 h - 16053, 1000)
//   sigma   : `3gpp` LOS 4.2 exp(-0.0046 h), NLOS 6 [dB]
LinkBudget rma_av(const ChannelParams& c, double d2d) {
  const double h = c.altitude;
  LinkBudget b = geometry(c, d2d, 4.2 * std::exp(-0.0046 * h), 6.0);
  const double lh = std::log10(h);
  const double ld = std::log10(b.d3d);
  const double fs = free_space_1m(c.carrier_ghz);
  b.pl_los_db = std::max(23.9 - 1.8 * lh, 20.0) * ld + fs;
  b.pl_nlos_db = std::max(b.pl_los_db, -12.0 + (35.0 - 5.3 * lh) * ld + fs);
  b.p_los = h > 40.0 ? 1.0
                     : los_probability(d2d, std::max(1350.8 * lh - 1602.0, 18.0),
                                       std::max(15021.0 * lh - 16053.0, 1000.0));
  return b;
}

}  // namespace

LinkBudget link_budget(const ChannelParams& c, double d2d) {
  switch (c.scenario) {
    case ChannelScenario::umi_av:
      return umi_av(c, d2d);
    case ChannelScenario::uma_av:
      return uma_av(c, d2d);
    case ChannelScenario::rma_av:
      return rma_av(c, d2d);
  }
  return umi_av(c, d2d);
}

}  // namespace mfswarm
