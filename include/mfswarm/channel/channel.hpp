#pragma once
// 3GPP TR 36.777 Annex B aerial channel: UMi-AV, UMa-AV and RMa-AV, one ChannelScenario each
// behind the same interface. Formulas: docs/model.md section 4.
// Units: distances [m], losses [dB], powers [W], bandwidth [Hz], rates [bit/s].
// Nothing here allocates after the first call (the quadrature tables are built once), and nothing
// but ChannelParams::from throws.
#include <memory>
#include <vector>

#include "mfswarm/config/scenario.hpp"

namespace mfswarm {

// Everything a link computation needs, derived once from a Scenario.
struct ChannelParams {
  ChannelScenario scenario = ChannelScenario::umi_av;
  double carrier_ghz = 2.0;                        // f_c [GHz]
  double tx_power_w = 0.19952623149688797;         // P_u [W] (23 dBm)
  double noise_w_per_hz = 5.0118723362727229e-21;  // N_0 [W/Hz] (-173 dBm/Hz)
  double bandwidth_hz = 200e3;                     // per-UAV bandwidth B [Hz]
  double altitude = 300.0;                         // UAV height h [m]
  double user_height = 0.0;                        // [m]
  ShadowingModel shadowing = ShadowingModel::paper;
  double shadow_sigma_db = 8.0;  // paper mode [dB]
  FadingModel fading = FadingModel::rayleigh;
  int hermite_nodes = 20;  // Gauss–Hermite nodes, 1..kMaxQuadratureNodes [-]

  // Throws InputError when h or the domain's largest d2D (max_d2d) is outside the model's
  // validity range (channel_validity, scenario.hpp), or a channel value is unusable (bandwidth
  // <= 0, node counts outside 1..kMaxQuadratureNodes). Every problem is reported together.
  static ChannelParams from(const Scenario& s);
};

// Large-scale figures of one link at horizontal distance d2d.
struct LinkBudget {
  double d2d = 0.0;            // [m]
  double d3d = 0.0;            // [m]
  double pl_los_db = 0.0;      // LOS path loss, with the free-space bound [dB]
  double pl_nlos_db = 0.0;     // NLOS path loss [dB]; >= pl_los_db, see link_budget()
  double p_los = 1.0;          // LOS probability [-]
  double sigma_los_db = 0.0;   // shadowing std of a LOS link [dB]
  double sigma_nlos_db = 0.0;  // shadowing std of a NLOS link [dB]
};

// Path losses, LOS probability and shadowing stds. Does not throw: the range is checked by from().
// PL_NLOS >= PL_LOS always for UMi-AV and RMa-AV (a max in their formulas). UMa-AV's table has
// no max: its NLOS loss is above LOS for d3D > 10^(13.06 / (24 - 7 log10 h)) m (7.9 m at
// h = 22.5 m, 91.3 m at 300 m), so wherever h - h_user exceeds that, e.g. for users on the ground.
LinkBudget link_budget(const ChannelParams& c, double d2d);

// Mean SNR a = P_u 10^(-loss/10) / (N_0 B) of a link with total loss [dB] and unit gain [-].
double mean_snr(const ChannelParams& c, double loss_db);

// R = B log2(1 + g P_u 10^(-loss/10) / (N_0 B)) for total loss [dB] (path loss + shadowing) and
// small-scale power gain g (|g|^2, Exp(1) under Rayleigh) [bit/s].
double link_rate(const ChannelParams& c, double loss_db, double gain);

// E_g[R] over the small-scale fading for a fixed total loss [dB]: under Rayleigh
// B e^(1/a) E1(1/a) / ln 2 with a = mean_snr; without fading the plain rate [bit/s].
double faded_rate(const ChannelParams& c, double loss_db);

// E[R] over lognormal shadowing S ~ N(0, sigma^2) dB (Gauss–Hermite, c.hermite_nodes) and fading,
// for a link state with path loss pl_db and shadowing std sigma_db [bit/s].
double shadowed_rate(const ChannelParams& c, double pl_db, double sigma_db);

// E[R] over LOS/NLOS, lognormal shadowing (Gauss–Hermite) and fading (closed form
// B e^(1/a) E1(1/a) / ln 2 for Rayleigh) at horizontal distance d2d [bit/s].
double expected_rate(const ChannelParams& c, double d2d);
double expected_rate(const ChannelParams& c, const LinkBudget& b);

// Per-step draws of one link, for the simulator. u_los ~ U(0,1): LOS when u_los < p_los.
// z_shadow ~ N(0,1): shadowing S = sigma z_shadow dB of the drawn state. u_fade ~ U(0,1]:
// fading gain g = -ln u_fade ~ Exp(1) under Rayleigh, g = 1 without fading. The first two are
// inline: the simulator's channel loop calls them once per UAV-step.
inline bool draw_los(const LinkBudget& b, double u_los) { return u_los < b.p_los; }
inline double draw_loss_db(const LinkBudget& b, double u_los, double z_shadow) {  // PL + S [dB]
  return draw_los(b, u_los) ? b.pl_los_db + b.sigma_los_db * z_shadow
                            : b.pl_nlos_db + b.sigma_nlos_db * z_shadow;
}
double fading_gain(const ChannelParams& c, double u_fade);  // g [-]
// The instantaneous rate link_rate(c, draw_loss_db(b, u_los, z_shadow), fading_gain(c, u_fade))
// [bit/s].
double draw_rate(const ChannelParams& c, const LinkBudget& b, double u_los, double z_shadow,
                 double u_fade);

class OrbitRate;

// The expected rate averaged over the user layout (Scenario::users): the share-weighted sum over
// the hotspots of each one's average, plus one term per cell of a user map. A uniform segment or
// disc and a truncated Gaussian are integrated by Gauss–Legendre quadrature with `user_nodes` per
// axis, on panels no wider than the UAV's height above the users (docs/model.md section 4). Build
// once; evaluating is cheap enough for every MFG grid node. Throws InputError as
// ChannelParams::from does. A loitering airframe (airframe.loiter_radius > 0 under rotary_wing)
// takes each link's rate averaged over its orbit about the position (orbit_rate.hpp).
class UserAveragedRate {
 public:
  explicit UserAveragedRate(const Scenario& s);
  ~UserAveragedRate();
  UserAveragedRate(UserAveragedRate&&) noexcept;
  // R-bar at UAV position z (z has s.geometry.dims components) [bit/s].
  double operator()(const double* z) const;
  // The same at (x, y); y is ignored on the line [bit/s].
  double at(double x, double y = 0.0) const;

  // The plane's parts, for evaluating R-bar on a grid without repeating work: hotspot k's own
  // average (its users alone, not weighted by its share) depends only on the distance q from its
  // centre [bit/s]; R-bar = sum_k share_k hotspot_at_distance(k, |z - c_k|) + map_at(z).
  int hotspots() const { return static_cast<int>(parts_.size()); }
  const Hotspot& hotspot(int k) const { return parts_[k].spot; }
  double hotspot_at_distance(int k, double q) const;
  // The line's: hotspot k's own average at UAV x (its users alone, not weighted by its share).
  double hotspot_on_line(int k, double x) const;
  bool has_map() const { return !map_w_.empty(); }
  double map_at(double x, double y) const;  // the map's share-weighted term [bit/s]

  const ChannelParams& params() const { return params_; }
  int nodes() const { return static_cast<int>(w_.size() + map_w_.size()); }  // user points [-]

 private:
  struct Part {
    Hotspot spot;
    int begin = 0, end = 0;  // its nodes in pos_, cos_, w_
    bool tabulated = false;  // split into panels: E[R] from table_
  };
  // The expected rate at d2d from table_ (linear in d2d) [bit/s].
  double tabulated_rate(double d2d) const;
  // A link's rate at d2d: the orbit average under a loiter, else from the table or exact [bit/s].
  double link(double d2d, bool tabulated) const;

  ChannelParams params_;
  int dims_ = 1;
  std::vector<Part> parts_;
  // Quadrature nodes and weights [-]. Line: user x positions pos_ [m], weights times the share.
  // Plane: polar nodes about the hotspot's centre, radius pos_ [m] and cos(theta) cos_ [-], theta
  // in (0, pi) (each hotspot is symmetric about the line from its centre to the UAV); weights sum
  // to 1 per hotspot.
  std::vector<double> pos_, cos_, w_;
  // User map: cell centres [m] and weights [-] (cells with users only).
  std::vector<double> map_x_, map_y_, map_w_;
  // E[R] on d2d = k * table_step_, for the plane map and for hotspots split into panels.
  std::vector<double> table_;         // [bit/s]
  double table_step_ = 0.0;           // [m]
  std::unique_ptr<OrbitRate> orbit_;  // a loiter's orbit-averaged rate, else null
};

}  // namespace mfswarm
