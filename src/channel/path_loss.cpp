// The formulas of each ChannelScenario, in one place: path losses, LOS probability, shadowing
// stds and the validity range. 3GPP TR 36.777 Annex B, Tables B-1 and B-2 (docs/model.md section
// 4). A new scenario (UMa-AV, RMa-AV) adds one case to each switch below.
#include <algorithm>
#include <cmath>

#include "mfswarm/channel/channel.hpp"
#include "mfswarm/core/units.hpp"

namespace mfswarm {
namespace {

// UMi-AV. fc [GHz], distances [m], log10 h with h the UAV height.
//   PL_FS   = 20 log10(40 pi d3D fc / 3)
//   PL_LOS  = max(PL_FS, 30.9 + (22.25 - 0.5 log10 h) log10 d3D + 20 log10 fc)
//   PL_NLOS = max(PL_LOS, 32.4 + (43.2 - 7.6 log10 h) log10 d3D + 20 log10 fc)
//   P_LOS   = 1 for d2D <= d1, else d1/d2D + exp(-d2D/p1) (1 - d1/d2D),
//             d1 = max(294.05 log10 h - 432.94, 18), p1 = 233.98 log10 h - 0.95
//   sigma   : `paper` one sigma for both states; `3gpp` LOS max(5 exp(-0.01 h), 2), NLOS 8 [dB]
LinkBudget umi_av(const ChannelParams& c, double d2d) {
  LinkBudget b;
  const double h = c.altitude;
  const double dh = h - c.user_height;
  const double lh = std::log10(h);
  const double lf = 20.0 * std::log10(c.carrier_ghz);
  b.d2d = d2d;
  b.d3d = std::sqrt(d2d * d2d + dh * dh);
  const double ld = std::log10(b.d3d);
  const double pl_fs = 20.0 * std::log10(40.0 * kPi * b.d3d * c.carrier_ghz / 3.0);
  b.pl_los_db = std::max(pl_fs, 30.9 + (22.25 - 0.5 * lh) * ld + lf);
  b.pl_nlos_db = std::max(b.pl_los_db, 32.4 + (43.2 - 7.6 * lh) * ld + lf);
  const double d1 = std::max(294.05 * lh - 432.94, 18.0);
  const double p1 = 233.98 * lh - 0.95;
  b.p_los = d2d <= d1 ? 1.0 : d1 / d2d + std::exp(-d2d / p1) * (1.0 - d1 / d2d);
  if (c.shadowing == ShadowingModel::tgpp) {
    b.sigma_los_db = std::max(5.0 * std::exp(-0.01 * h), 2.0);
    b.sigma_nlos_db = 8.0;
  } else {
    b.sigma_los_db = b.sigma_nlos_db = c.shadow_sigma_db;
  }
  return b;
}

}  // namespace

ValidityRange validity_range(ChannelScenario scenario) {
  switch (scenario) {
    case ChannelScenario::umi_av:
      return {22.5, 300.0, 4000.0};  // Table B-2: 22.5 m < h_UT <= 300 m, d2D <= 4 km
  }
  return {};
}

LinkBudget link_budget(const ChannelParams& c, double d2d) {
  switch (c.scenario) {
    case ChannelScenario::umi_av:
      return umi_av(c, d2d);
  }
  return umi_av(c, d2d);
}

}  // namespace mfswarm
