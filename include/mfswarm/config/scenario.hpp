#pragma once
// The scenario: every input of a study, as plain structs. Members start zeroed; paper_defaults()
// is the one place that gives them values, each with its reason.
// It is loaded and validated once, and is
// const from then on; mutable state lives in the solver's and the simulator's own state structs.
// YAML keys are the member paths below (section.field), e.g. `mfg.gamma`, `wind.model`.
// Units are in brackets; [-] means dimensionless.
#include <cstdint>
#include <string>
#include <vector>

#include "mfswarm/airframe/spec.hpp"

namespace mfswarm {

struct Scenario;

// Where the UAVs fly.
struct Geometry {
  int dims{};                // 1 = the line (x), 2 = the plane (x, y) [-]
  double altitude{};         // UAV altitude h [m]
  double x_min{};            // domain, x [m]
  double x_max{};            // [m]
  double y_min{};            // domain, y, plane only [m]
  double y_max{};            // [m]
  int num_uavs{};            // N [-]
  double safety_distance{};  // collision-safe separation d_s [m]
};

enum class Pairing { random, sorted };

// User-aware types (docs/model.md section 6, "Types"): one population (the paper's game), a type
// per hotspot of users.hotspots, or K bins of equal user mass along x.
enum class UserTypes { one, hotspot, bins };

enum class HotspotShape { uniform, gaussian };

// One hotspot of users: a uniform segment (line) or disc (plane) of diameter `size`, or an
// isotropic Gaussian of std `size` truncated at kGaussianCut std from its centre.
struct Hotspot {
  double center_x{};  // [m]
  double center_y{};  // plane only [m]
  HotspotShape shape{};
  double size{};   // uniform: segment length or disc diameter; gaussian: std [m]
  double share{};  // share of the users in this hotspot [-]; the shares sum to 1
};
inline constexpr double kGaussianCut = 4.0;  // a Gaussian hotspot's support radius [std]

// A user-density map over the whole UAV domain, read from a CSV file of `rows` lines of `cols`
// values. The line: one column, row i the i-th of `rows` equal x cells from x_min. The plane: row
// k the k-th y cell from y_min, column i the i-th x cell from x_min. Users are uniform inside each
// cell.
struct UserMap {
  std::string file;            // the CSV file as resolved at load time; empty: no map
  int rows{}, cols{};          // [-]
  std::vector<double> weight;  // share of the users in each cell, summing to 1 [-] (rows x cols)
};

// Ground users: one per UAV, at user_height. The layout is `hotspots`, or `map`, or, when both
// are empty, one uniform hotspot at (center_x, center_y) of diameter `extent` (the shorthand).
struct Users {
  double center_x{};              // centre of the user area [m]
  double center_y{};              // plane only [m]
  double extent{};                // segment length (line) or disc diameter (plane) [m]
  double height{};                // user height above ground [m]
  UserTypes types{};              // the game's populations: one, a type per hotspot, or bins
  int type_count{};               // K for `bins` [-]
  Pairing pairing{};              // UAV i serves user i after a random or a sorted pairing
  std::vector<Hotspot> hotspots;  // YAML users.hotspots (a list)
  UserMap map;                    // YAML users.map (a CSV file name)
};

// The hotspots of a layout: `hotspots`, or the shorthand as one uniform hotspot of share 1;
// empty for a map.
std::vector<Hotspot> user_hotspots(const Users& u);

// Half the width of a hotspot's support: extent / 2, or kGaussianCut std [m].
double hotspot_radius(const Hotspot& h);

// How the users split into the game's types (users.types, user_types.cpp): K types with masses
// pi_k summing to 1; under `bins` the K + 1 edges along x of equal user mass (the x-marginal's
// quantiles k / K; the outer two are -inf and +inf), under `hotspot` no edges (a user's type is
// its hotspot), under `one` one type of mass 1.
struct TypePartition {
  std::vector<double> edges;                  // [m]
  std::vector<double> mass;                   // pi_k [-]
  double support_lo = 0.0, support_hi = 0.0;  // bins: where the users are along x [m]
  int count() const { return static_cast<int>(mass.size()); }
  // The type of a user drawn from hotspot `hotspot` (its index, or -1 for a map cell) at x [m].
  int type_of(int hotspot, double x) const;
};
TypePartition type_partition(const Scenario& s);

// Initial UAV density: an isotropic Gaussian.
struct InitialDensity {
  double mean_x{};  // [m]
  double mean_y{};  // plane only [m]
  double std{};     // standard deviation [m]; paper's N(210, sqrt(30)), read as std
};

enum class WindModel { brownian, ou };

// Wind. brownian: dz = (v + A) dt + eta dW (the paper's SDE).
// ou: dz = (v + u) dt, du = -theta (u - A) dt + sigma_u dW (exact OU transition for u).
struct Wind {
  WindModel model{};
  double mean_x{};        // mean wind A, x [m/s]
  double mean_y{};        // plane only [m/s]
  double eta{};           // Brownian intensity eta_A [m/s^0.5]
  double theta{};         // OU mean-reversion rate [1/s]
  double sigma_u{};       // OU gust intensity [m/s^1.5]; sigma_u / theta -> eta recovers brownian
  double common_share{};  // share of the noise variance common to all UAVs [-], in [0, 1]
};

enum class ChannelScenario { umi_av, uma_av, rma_av };  // 3GPP TR 36.777 Annex B
enum class ShadowingModel { paper, tgpp };              // YAML: "paper" (one sigma) or "3gpp"
enum class FadingModel { rayleigh, none };
enum class BandwidthMode { shared, per_uav };  // shared: total / N; per_uav: fixed per UAV
// How the simulator's LOS state and shadowing evolve: drawn afresh each step, or spatially
// consistent along the UAV's path (docs/model.md section 9). The mean-field side is the same.
enum class ChannelConsistency { independent, spatial };

struct Channel {
  ChannelScenario scenario{};
  double carrier_ghz{};       // f_c [GHz]
  double tx_power_dbm{};      // P_u [dBm]
  double noise_dbm_per_hz{};  // N_0 [dBm/Hz]
  BandwidthMode bandwidth_mode{};
  double bandwidth_total_hz{};    // shared mode: split equally among N UAVs [Hz]
  double bandwidth_per_uav_hz{};  // per_uav mode [Hz]
  ShadowingModel shadowing{};
  double shadow_sigma_db{};  // paper mode: sigma for every link [dB]
  FadingModel fading{};
  int hermite_nodes{};               // Gauss–Hermite nodes for the shadowing average [-]
  int user_nodes{};                  // Gauss–Legendre nodes per axis for the user average [-]
  ChannelConsistency consistency{};  // simulator only: independent or spatial per-step draws
};

enum class Congestion { none, gust, collision };
enum class BaselineSelection { min_norm, flock };  // how w_e = 0 picks among its equilibria

struct Costs {
  double w_e{};              // energy weight [-]
  double w_f{};              // flocking weight [-]
  double a_e{};              // fixed power besides transmission [W]
  double a_m{};              // UAV mass in the kinetic term 1/2 a_m v^2 [kg] (airframe kinetic)
  double rate_unit{};        // rate unit inside the cost [bit/s]; 1e6: rates in Mbit/s
  Congestion congestion{};   // collision-aware coupling (docs/model.md section 7)
  double w_c{};              // `collision` coupling weight (Lagrange multiplier) [-]
  double collision_width{};  // std of the Gaussian smoothed indicator phi [m]
  BaselineSelection baseline{};
};

enum class FpkScheme { upwind, muscl, weno5 };
enum class Iteration { picard, anderson };
// How the plane's solver stores its control iterate v at every level: automatic (single precision
// beyond 1024 levels, else double), double, single.
enum class VelocityStorage { automatic, double_precision, single_precision };

// The mean-field game: interaction kernel K(d) = (1/gamma + d^2)^beta and the numerics.
struct Mfg {
  double gamma{};  // collision-aversion factor [1/m^2]
  double beta{};   // kernel exponent [-], 0 < beta <= 0.5
  double dx{};     // cell size [m]
  double dt{};     // time step [s]
  FpkScheme scheme{};
  Iteration iteration{};
  double tolerance{};            // fixed-point tolerance on the relative change of m and v [-]
  int max_iterations{};          // [-]
  double damping{};              // Picard relaxation: new = (1 - damping) old + damping update [-]
  int anderson_window{};         // [-]
  double anderson_mixing{};      // initial Anderson mixing; above 0.1 it is halved (down to 0.1)
                                 // when the residual grows [-]
  double control_tolerance{};    // relative residual of the per-time control solve [-]
  int control_max_iterations{};  // [-]
  int table_every{};             // the policy table keeps every k-th time level [steps]
  double plain_mixing{};         // plane: the step of the levels between Anderson's coarse
                                 // levels; 0 = anderson_mixing [-]
  int coarse_grids{};            // grid continuation: solves at 2^k dx, .., 2 dx come first [-]
  int checkpoint_every{};        // the density is kept at every k-th level and recomputed in
                                 // between; 0 = automatic (docs/model.md section 10) [steps]
  VelocityStorage velocity_storage{};
};

// cucker_smale: the full-information Cucker–Smale flock (docs/model.md section 9), no table.
enum class ControlMode { table, local, none, cucker_smale };
// The most UAVs `cucker_smale` flies by exact sums, O(N^2) per step [-].
inline constexpr int kCuckerSmaleMaxUavs = 10000;
// How `cucker_smale` sums the alignment: exact pairs, or on a mesh (line, no repulsion: docs/
// model.md section 9); automatic ("auto"): exact up to kCuckerSmaleMaxUavs, else the mesh.
enum class CsMethod { automatic, exact, mesh };
enum class LocalRate { expected, large_scale, instantaneous };
// grid: exact uniform cell list; automatic ("auto"): fcl for small swarms, else sort or grid.
enum class CollisionEngine { fcl, sort, brute, grid, automatic };

struct Sim {
  double dt{};           // Euler–Maruyama step [s]
  int replications{};    // Monte Carlo replications [-]
  std::uint32_t seed{};  // Philox key word; same seed, same data [-]
  ControlMode control{};
  LocalRate local_rate{};  // which rate feeds `local` control
  int collision_every{};   // count collisions every k steps [steps]
  CollisionEngine collision_engine{};
  int snapshot_every{};  // store positions every k steps; 0 = never [steps]
  // `cucker_smale` control: dv_i/dt = (K_a / N) sum_j psi(|z_j - z_i|) (v_j - v_i)
  // + K_r sum_{j != i} (z_i - z_j) / |z_i - z_j|^(2 theta), psi = (1/gamma + r^2)^-beta (mfg.*).
  double cs_alignment{};           // K_a [m^(2 beta)/s]
  double cs_repulsion{};           // K_r [m^(2 theta)/s^2]; 0: no repulsion
  double cs_repulsion_exponent{};  // theta [-], > 1
  double cs_velocity_std{};        // std of the initial velocity per axis, mean 0 [m/s]
  CsMethod cs_method{};            // exact pair sums or the mesh
};

struct Output {
  int compression{};       // gzip level of HDF5 datasets, 0 = none [-]
  bool per_replication{};  // store per-replication series besides mean and CI
};

struct Scenario {
  Geometry geometry;
  Users users;
  InitialDensity initial;
  Wind wind;
  Channel channel;
  Costs costs;
  AirframeSpec airframe;  // YAML `airframe.*` (airframe/spec.hpp)
  double horizon{};       // YAML `time.horizon`: simulated time T [s]
  Mfg mfg;
  Sim sim;
  Output output;
};

// The paper's Section IV scenario, each default with its reason (defaults.cpp).
Scenario paper_defaults();

// Per-UAV bandwidth [Hz] for this scenario.
double bandwidth_per_uav(const Scenario& s);

// Where a ChannelScenario's formulas hold (3GPP TR 36.777 Tables B-1, B-2): the one table that
// validation (config) and ChannelParams::from (channel) both check against (channel_validity.cpp).
struct ChannelValidity {
  const char* name{};     // "UMi-AV", "UMa-AV", "RMa-AV", as messages print it
  double altitude_min{};  // h must be > this [m]
  double altitude_max{};  // h must be <= this [m]
  double d2d_max{};       // [m]
};
const ChannelValidity& channel_validity(ChannelScenario scenario);

// The farthest UAV-user pair of a scenario over the domain and the user layout (users.cpp): per
// hotspot, on the line a domain end against the far end of its support, in the plane the domain
// corner farthest from its centre plus its support radius; a map covers the whole domain.
struct FarthestLink {
  double d2d = 0.0;      // horizontal distance [m]
  const char* key = "";  // the domain key whose end is farthest, e.g. "geometry.x_max"
};
FarthestLink farthest_link(const Scenario& s);
double max_d2d(const Scenario& s);  // farthest_link(s).d2d [m]

}  // namespace mfswarm
