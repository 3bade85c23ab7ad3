#pragma once
// 3GPP TR 36.777 Annex B aerial channel (UMi-AV; UMa-AV and RMa-AV slot in as further
// ChannelScenario values of the same interface). Formulas: ../shared/design/MODEL.md section 3.
// Units: distances [m], losses [dB], powers [W], bandwidth [Hz], rates [bit/s].
#include <vector>

#include "mfswarm/config/scenario.hpp"

namespace mfswarm {

// Everything a link computation needs, derived once from a Scenario.
struct ChannelParams {
  ChannelScenario scenario = ChannelScenario::umi_av;
  double carrier_ghz = 2.0;       // f_c [GHz]
  double tx_power_w = 0.2;        // P_u [W]
  double noise_w_per_hz = 0.0;    // N_0 [W/Hz]
  double bandwidth_hz = 200e3;    // per-UAV bandwidth B [Hz]
  double altitude = 300.0;        // UAV height h [m]
  double user_height = 0.0;       // [m]
  ShadowingModel shadowing = ShadowingModel::paper;
  double shadow_sigma_db = 8.0;   // paper mode [dB]
  FadingModel fading = FadingModel::rayleigh;
  int hermite_nodes = 20;

  // Throws InputError when h or the domain's largest d2D is outside the model's validity range
  // (22.5 m < h <= 300 m, d2D <= 4 km).
  static ChannelParams from(const Scenario& s);
};

// Large-scale figures of one link at horizontal distance d2d.
struct LinkBudget {
  double d2d = 0.0;           // [m]
  double d3d = 0.0;           // [m]
  double pl_los_db = 0.0;     // LOS path loss, with the free-space bound [dB]
  double pl_nlos_db = 0.0;    // NLOS path loss, >= pl_los_db [dB]
  double p_los = 1.0;         // LOS probability [-]
  double sigma_los_db = 0.0;  // shadowing std of a LOS link [dB]
  double sigma_nlos_db = 0.0; // shadowing std of a NLOS link [dB]
};

// Path losses, LOS probability and shadowing stds. Does not throw: the range is checked by from().
LinkBudget link_budget(const ChannelParams& c, double d2d);

// R = B log2(1 + g P_u 10^(-loss/10) / (N_0 B)) for total loss [dB] (path loss + shadowing) and
// small-scale power gain g (|g|^2, Exp(1) under Rayleigh) [bit/s].
double link_rate(const ChannelParams& c, double loss_db, double gain);

// E[R] over LOS/NLOS, lognormal shadowing (Gauss–Hermite) and fading (closed form
// B e^(1/a) E1(1/a) / ln 2 for Rayleigh) at horizontal distance d2d [bit/s].
double expected_rate(const ChannelParams& c, double d2d);

// The expected rate averaged over the user distribution (uniform segment on the line, uniform disc
// in the plane, from Scenario::users), by Gauss–Legendre quadrature with `user_nodes` per axis.
// Build once; evaluating is cheap enough for every MFG grid node.
class UserAveragedRate {
 public:
  explicit UserAveragedRate(const Scenario& s);
  // R-bar at UAV position z (z has s.geometry.dims components) [bit/s].
  double operator()(const double* z) const;

 private:
  ChannelParams params_;
  int dims_ = 1;
  // Quadrature: user positions (x, y) and weights summing to 1.
  std::vector<double> ux_, uy_, w_;
};

}  // namespace mfswarm
