// The field table of scenario.hpp: one row per member, in the dump's order.
#include "mfswarm/config/fields.hpp"

#include <array>
#include <limits>
#include <type_traits>
#include <utility>

namespace mfswarm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Ranges by shape.
constexpr Range any() { return {-kInf, kInf, true, true}; }
constexpr Range above(double lo) { return {lo, kInf, true, true}; }                // (lo, inf)
constexpr Range at_least(double lo) { return {lo, kInf, false, true}; }            // [lo, inf)
constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }    // [lo, hi]
constexpr Range left_open(double lo, double hi) { return {lo, hi, true, false}; }  // (lo, hi]
constexpr Range open(double lo, double hi) { return {lo, hi, true, true}; }        // (lo, hi)

// The member reached from a Scenario by a path of member pointers, e.g. <&Scenario::mfg,
// &Mfg::gamma>: a left fold of .* over the path.
template <auto... Path>
struct At {
  static auto& ref(Scenario& s) { return (s.*....*Path); }
  static const auto& ref(const Scenario& s) { return (s.*....*Path); }
  using T = std::remove_cvref_t<decltype(ref(std::declval<Scenario&>()))>;

  static double get(const Scenario& s) {
    if constexpr (std::is_enum_v<T>)
      return static_cast<double>(static_cast<std::underlying_type_t<T>>(ref(s)));
    else
      return static_cast<double>(ref(s));
  }
  static void set(Scenario& s, double v) {
    if constexpr (std::is_same_v<T, bool>)
      ref(s) = v != 0.0;
    else if constexpr (std::is_enum_v<T>)
      ref(s) = static_cast<T>(static_cast<std::underlying_type_t<T>>(v));
    else
      ref(s) = static_cast<T>(v);
  }
  static constexpr FieldType type() {
    if constexpr (std::is_same_v<T, double>) return FieldType::real;
    if constexpr (std::is_same_v<T, int>) return FieldType::integer;
    if constexpr (std::is_same_v<T, std::uint32_t>) return FieldType::uint32;
    if constexpr (std::is_same_v<T, bool>) return FieldType::boolean;
    if constexpr (std::is_enum_v<T>) return FieldType::enumeration;
  }
};

template <auto... Path>
constexpr Field num(std::string_view key, std::string_view unit, Range r, std::string_view what) {
  static_assert(At<Path...>::type() != FieldType::enumeration, "enumerations take names");
  return {key, At<Path...>::type(), unit, what, r, {}, &At<Path...>::get, &At<Path...>::set};
}

template <auto... Path>
constexpr Field choice(std::string_view key, std::span<const std::string_view> names,
                       std::string_view what) {
  static_assert(At<Path...>::type() == FieldType::enumeration ||
                At<Path...>::type() == FieldType::boolean);
  return {key,
          At<Path...>::type(),
          "-",
          what,
          closed(0, static_cast<double>(names.size()) - 1),
          names,
          &At<Path...>::get,
          &At<Path...>::set};
}

// YAML spelling of every enumerator, in declaration order (scenario.hpp).
constexpr std::array<std::string_view, 2> kPairing{"random", "sorted"};
constexpr std::array<std::string_view, 3> kUserTypes{"one", "hotspot", "bins"};
constexpr std::array<std::string_view, 2> kWindModel{"brownian", "ou"};
constexpr std::array<std::string_view, 3> kChannelScenario{"umi_av", "uma_av", "rma_av"};
constexpr std::array<std::string_view, 2> kShadowing{"paper", "3gpp"};  // tgpp is "3gpp"
constexpr std::array<std::string_view, 2> kFading{"rayleigh", "none"};
constexpr std::array<std::string_view, 2> kBandwidth{"shared", "per_uav"};
constexpr std::array<std::string_view, 2> kConsistency{"independent", "spatial"};
constexpr std::array<std::string_view, 3> kCongestion{"none", "gust", "collision"};
constexpr std::array<std::string_view, 2> kBaseline{"min_norm", "flock"};
constexpr std::array<std::string_view, 2> kAirframe{"kinetic", "rotary_wing"};
constexpr std::array<std::string_view, 3> kScheme{"upwind", "muscl", "weno5"};
constexpr std::array<std::string_view, 2> kIteration{"picard", "anderson"};
constexpr std::array<std::string_view, 3> kVelocityStorage{"auto", "double", "single"};
constexpr std::array<std::string_view, 4> kControl{"table", "local", "none", "cucker_smale"};
constexpr std::array<std::string_view, 3> kLocalRate{"expected", "large_scale", "instantaneous"};
constexpr std::array<std::string_view, 3> kCsMethod{"auto", "exact", "mesh"};
constexpr std::array<std::string_view, 5> kEngine{"fcl", "sort", "brute", "grid", "auto"};
constexpr std::array<std::string_view, 2> kBool{"false", "true"};

using S = Scenario;
using G = Geometry;
using U = Users;
using I = InitialDensity;
using W = Wind;
using C = Channel;
using K = Costs;
using M = Mfg;
using X = Sim;
using O = Output;
using F = AirframeSpec;
constexpr double kIntMax = std::numeric_limits<int>::max();
constexpr double kU32Max = std::numeric_limits<std::uint32_t>::max();
constexpr int kMaxNodes = 64;  // the channel layer's quadrature tables hold 1..64 nodes

// clang-format off
const std::array kFields{
  num<&S::geometry, &G::dims>("geometry.dims", "-", closed(1, 2), "1 = the line (x), 2 = the plane (x, y)"),
  num<&S::geometry, &G::altitude>("geometry.altitude", "m", above(0), "UAV altitude h"),
  num<&S::geometry, &G::x_min>("geometry.x_min", "m", any(), "domain, lower x"),
  num<&S::geometry, &G::x_max>("geometry.x_max", "m", any(), "domain, upper x"),
  num<&S::geometry, &G::y_min>("geometry.y_min", "m", any(), "domain, lower y (plane only)"),
  num<&S::geometry, &G::y_max>("geometry.y_max", "m", any(), "domain, upper y (plane only)"),
  num<&S::geometry, &G::num_uavs>("geometry.num_uavs", "-", closed(2, 1e7), "number of UAVs N"),
  num<&S::geometry, &G::safety_distance>("geometry.safety_distance", "m", above(0), "collision-safe separation d_s"),

  num<&S::users, &U::center_x>("users.center_x", "m", any(), "centre of the user area, x"),
  num<&S::users, &U::center_y>("users.center_y", "m", any(), "centre of the user area, y (plane only)"),
  num<&S::users, &U::extent>("users.extent", "m", at_least(0), "user segment length (line) or disc diameter (plane)"),
  num<&S::users, &U::height>("users.height", "m", at_least(0), "user height above ground"),
  choice<&S::users, &U::types>("users.types", kUserTypes, "the game's UAV types by their users: one population (the paper's), one per hotspot of the layout, or users.type_count bins of equal user mass along x"),
  num<&S::users, &U::type_count>("users.type_count", "-", closed(1, 4096), "bins: the number of types K"),
  choice<&S::users, &U::pairing>("users.pairing", kPairing, "how UAV i is paired with user i"),

  num<&S::initial, &I::mean_x>("initial.mean_x", "m", any(), "mean of the initial Gaussian density, x"),
  num<&S::initial, &I::mean_y>("initial.mean_y", "m", any(), "mean, y (plane only)"),
  num<&S::initial, &I::std>("initial.std", "m", above(0), "standard deviation of the initial density"),

  choice<&S::wind, &W::model>("wind.model", kWindModel, "brownian: the paper's SDE; ou: Ornstein-Uhlenbeck gusts"),
  num<&S::wind, &W::mean_x>("wind.mean_x", "m/s", any(), "mean wind A, x"),
  num<&S::wind, &W::mean_y>("wind.mean_y", "m/s", any(), "mean wind, y (plane only)"),
  num<&S::wind, &W::eta>("wind.eta", "m/s^0.5", at_least(0), "Brownian intensity eta_A"),
  num<&S::wind, &W::theta>("wind.theta", "1/s", above(0), "OU mean-reversion rate"),
  num<&S::wind, &W::sigma_u>("wind.sigma_u", "m/s^1.5", at_least(0), "OU gust intensity"),
  num<&S::wind, &W::common_share>("wind.common_share", "-", closed(0, 1), "share of the noise variance common to all UAVs"),

  choice<&S::channel, &C::scenario>("channel.scenario", kChannelScenario, "3GPP TR 36.777 Annex B channel model"),
  num<&S::channel, &C::carrier_ghz>("channel.carrier_ghz", "GHz", left_open(0, 100), "carrier frequency f_c"),
  num<&S::channel, &C::tx_power_dbm>("channel.tx_power_dbm", "dBm", closed(-100, 100), "transmit power P_u"),
  num<&S::channel, &C::noise_dbm_per_hz>("channel.noise_dbm_per_hz", "dBm/Hz", closed(-300, 0), "noise power spectral density N_0"),
  choice<&S::channel, &C::bandwidth_mode>("channel.bandwidth_mode", kBandwidth, "shared: total / N per UAV; per_uav: fixed per UAV"),
  num<&S::channel, &C::bandwidth_total_hz>("channel.bandwidth_total_hz", "Hz", above(0), "total bandwidth (shared mode)"),
  num<&S::channel, &C::bandwidth_per_uav_hz>("channel.bandwidth_per_uav_hz", "Hz", above(0), "bandwidth per UAV (per_uav mode)"),
  choice<&S::channel, &C::shadowing>("channel.shadowing", kShadowing, "paper: one sigma for every link; 3gpp: LOS/NLOS sigmas"),
  num<&S::channel, &C::shadow_sigma_db>("channel.shadow_sigma_db", "dB", closed(0, 100), "shadowing standard deviation (paper mode)"),
  choice<&S::channel, &C::fading>("channel.fading", kFading, "small-scale fading"),
  num<&S::channel, &C::hermite_nodes>("channel.hermite_nodes", "-", closed(1, kMaxNodes), "Gauss-Hermite nodes of the shadowing average"),
  num<&S::channel, &C::user_nodes>("channel.user_nodes", "-", closed(1, kMaxNodes), "Gauss-Legendre nodes per axis of the user average"),
  choice<&S::channel, &C::consistency>("channel.consistency", kConsistency, "simulator: LOS state and shadowing drawn afresh each step, or spatially consistent (3GPP TR 38.901 7.6.3)"),

  num<&S::costs, &K::w_e>("costs.w_e", "-", at_least(0), "energy weight w_e"),
  num<&S::costs, &K::w_f>("costs.w_f", "-", at_least(0), "flocking weight w_f"),
  num<&S::costs, &K::a_e>("costs.a_e", "W", at_least(0), "fixed power besides transmission a_e"),
  num<&S::costs, &K::a_m>("costs.a_m", "kg", above(0), "UAV mass a_m in the kinetic term a_m v^2 / 2 of airframe.model kinetic; unused under rotary_wing, whose power curve replaces a_m v^2 / 2 (its mass is in airframe.induced_power)"),
  num<&S::costs, &K::rate_unit>("costs.rate_unit", "bit/s", above(0), "rate unit inside the cost; 1e6: rates in Mbit/s"),
  choice<&S::costs, &K::congestion>("costs.congestion", kCongestion, "collision-aware coupling of the HJB"),
  num<&S::costs, &K::w_c>("costs.w_c", "-", at_least(0), "collision coupling weight (Lagrange multiplier)"),
  num<&S::costs, &K::collision_width>("costs.collision_width", "m", above(0), "std of the Gaussian smoothed collision indicator"),
  choice<&S::costs, &K::baseline>("costs.baseline", kBaseline, "equilibrium picked when w_e = 0"),

  choice<&S::airframe, &F::model>("airframe.model", kAirframe, "kinetic: the paper's 1/2 a_m v^2, hovering free; rotary_wing: a multirotor's propulsion power (Zeng, Xu, Zhang 2019); the keys below are rotary_wing's"),
  num<&S::airframe, &F::blade_power>("airframe.blade_power", "W", at_least(0), "P0, blade profile power in hover"),
  num<&S::airframe, &F::induced_power>("airframe.induced_power", "W", at_least(0), "P_i, induced power in hover"),
  num<&S::airframe, &F::tip_speed>("airframe.tip_speed", "m/s", above(0), "U_tip, rotor blade tip speed"),
  num<&S::airframe, &F::induced_velocity>("airframe.induced_velocity", "m/s", above(0), "v0, mean rotor induced velocity in hover"),
  num<&S::airframe, &F::drag_ratio>("airframe.drag_ratio", "-", at_least(0), "d0, fuselage drag ratio"),
  num<&S::airframe, &F::air_density>("airframe.air_density", "kg/m^3", at_least(0), "rho, air density"),
  num<&S::airframe, &F::rotor_solidity>("airframe.rotor_solidity", "-", at_least(0), "s, rotor solidity"),
  num<&S::airframe, &F::rotor_area>("airframe.rotor_area", "m^2", at_least(0), "A, rotor disc area"),
  num<&S::airframe, &F::max_airspeed>("airframe.max_airspeed", "m/s", above(0), "the largest airspeed"),
  num<&S::airframe, &F::loiter_radius>("airframe.loiter_radius", "m", at_least(0), "a UAV holds its place by circling at this radius (the swarm in one phase); 0 = by hovering, a relaxed control"),
  num<&S::airframe, &F::max_acceleration>("airframe.max_acceleration", "m/s^2", above(0), "the largest change of a UAV's control velocity per second; the agents obey it"),

  num<&S::horizon>("time.horizon", "s", above(0), "simulated time T"),

  num<&S::mfg, &M::gamma>("mfg.gamma", "1/m^2", above(0), "collision-aversion factor gamma"),
  num<&S::mfg, &M::beta>("mfg.beta", "-", left_open(0, 0.5), "kernel exponent beta of (1/gamma + d^2)^beta"),
  num<&S::mfg, &M::dx>("mfg.dx", "m", above(0), "cell size"),
  num<&S::mfg, &M::dt>("mfg.dt", "s", above(0), "time step"),
  choice<&S::mfg, &M::scheme>("mfg.scheme", kScheme, "FPK advection scheme"),
  choice<&S::mfg, &M::iteration>("mfg.iteration", kIteration, "fixed-point iteration"),
  num<&S::mfg, &M::tolerance>("mfg.tolerance", "-", open(0, 1), "fixed-point tolerance on the relative change of m and v"),
  num<&S::mfg, &M::max_iterations>("mfg.max_iterations", "-", closed(1, 1e7), "fixed-point iteration limit"),
  num<&S::mfg, &M::damping>("mfg.damping", "-", left_open(0, 1), "Picard relaxation: new = (1 - damping) old + damping update"),
  num<&S::mfg, &M::anderson_window>("mfg.anderson_window", "-", closed(1, 1000), "Anderson history length"),
  num<&S::mfg, &M::anderson_mixing>("mfg.anderson_mixing", "-", left_open(0, 1), "Anderson mixing parameter"),
  num<&S::mfg, &M::control_tolerance>("mfg.control_tolerance", "-", open(0, 1), "relative residual of the per-time control solve"),
  num<&S::mfg, &M::control_max_iterations>("mfg.control_max_iterations", "-", closed(1, 1e7), "control solve iteration limit"),
  num<&S::mfg, &M::table_every>("mfg.table_every", "steps", closed(1, 1e6), "the policy table keeps every k-th time level"),
  num<&S::mfg, &M::plain_mixing>("mfg.plain_mixing", "-", closed(0, 1), "plane: step of the levels between Anderson's coarse levels; 0 = anderson_mixing"),
  num<&S::mfg, &M::coarse_grids>("mfg.coarse_grids", "-", closed(0, 6), "grid continuation: first solve on grids 2^k, .., 2 times coarser, each starting the next"),
  num<&S::mfg, &M::checkpoint_every>("mfg.checkpoint_every", "steps", closed(0, 1e6), "the density is kept at every k-th level and recomputed in between (1 = every level); 0 = automatic: every level up to 1024 levels, else k = ceil(sqrt(levels))"),
  choice<&S::mfg, &M::velocity_storage>("mfg.velocity_storage", kVelocityStorage, "plane, Anderson: the control iterate at every level in double or single precision; auto = single beyond 1024 levels"),

  num<&S::sim, &X::dt>("sim.dt", "s", above(0), "Euler-Maruyama step"),
  num<&S::sim, &X::replications>("sim.replications", "-", closed(1, 1e6), "Monte Carlo replications"),
  num<&S::sim, &X::seed>("sim.seed", "-", closed(0, kU32Max), "Philox key word; same seed, same data"),
  choice<&S::sim, &X::control>("sim.control", kControl, "table: v*(t, x); local: Proposition 1 with the UAV's own rate; none: wind drift; cucker_smale: the full-information Cucker-Smale flock"),
  choice<&S::sim, &X::local_rate>("sim.local_rate", kLocalRate, "which rate feeds local control"),
  num<&S::sim, &X::collision_every>("sim.collision_every", "steps", closed(1, kIntMax), "count collisions every k steps"),
  choice<&S::sim, &X::collision_engine>("sim.collision_engine", kEngine, "pair counter"),
  num<&S::sim, &X::snapshot_every>("sim.snapshot_every", "steps", closed(0, kIntMax), "store positions every k steps; 0 = never"),
  num<&S::sim, &X::cs_alignment>("sim.cs_alignment", "m^(2 beta)/s", at_least(0), "cucker_smale: alignment strength K_a of (K_a / N) sum_j psi(r_ij) (v_j - v_i), psi = (1/mfg.gamma + r^2)^-mfg.beta"),
  num<&S::sim, &X::cs_repulsion>("sim.cs_repulsion", "m^(2 theta)/s^2", at_least(0), "cucker_smale: repulsion strength K_r of K_r sum_j (z_i - z_j) / r_ij^(2 theta); 0 = none"),
  num<&S::sim, &X::cs_repulsion_exponent>("sim.cs_repulsion_exponent", "-", above(1), "cucker_smale: repulsion exponent theta (force ~ r^(1 - 2 theta))"),
  num<&S::sim, &X::cs_velocity_std>("sim.cs_velocity_std", "m/s", at_least(0), "cucker_smale: std of each UAV's initial velocity per axis (mean 0)"),
  choice<&S::sim, &X::cs_method>("sim.cs_method", kCsMethod, "cucker_smale: how the alignment is summed: exact pairs, or on a mesh (line, no repulsion; relative error per pair <= 1e-4 of psi(0)); auto = exact up to 10000 UAVs, else the mesh"),

  num<&S::output, &O::compression>("output.compression", "-", closed(0, 9), "gzip level of HDF5 datasets, 0 = none"),
  choice<&S::output, &O::per_replication>("output.per_replication", kBool, "store per-replication series besides mean and CI"),
};
// clang-format on

}  // namespace

std::span<const Field> scenario_fields() { return kFields; }

const Field* find_field(std::string_view key) {
  for (const Field& f : kFields)
    if (f.key == key) return &f;
  return nullptr;
}

std::vector<std::string_view> scenario_sections() {
  std::vector<std::string_view> out;
  for (const Field& f : kFields)
    if (out.empty() || out.back() != f.section()) out.push_back(f.section());
  return out;
}

std::string_view Field::section() const { return key.substr(0, key.find('.')); }
std::string_view Field::name() const { return key.substr(key.find('.') + 1); }

}  // namespace mfswarm
