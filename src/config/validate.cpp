// validate(): every field's range (from the field table), then the consistency of combinations.
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "internal.hpp"
#include "mfswarm/airframe/flight_model.hpp"
#include "mfswarm/config/load.hpp"

namespace mfswarm {
namespace {

using config_detail::range_message;

constexpr double kMinCells = 10;   // fewer cells cannot resolve the initial density
constexpr double kMaxCells = 1e6;  // memory of the policy table: nt x cells doubles per field
constexpr double kWhole = 1e-6;    // relative distance from a whole number that still counts

// Numbers in messages that are results of arithmetic (cell and step counts).
std::string approx(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}
std::string num(double v) { return shortest(v); }

bool whole(double n) { return std::abs(n - std::round(n)) <= kWhole * std::max(1.0, n); }

class Checker {
 public:
  explicit Checker(const KeyLocator& where) : where_(where) {}

  // Field ranges, from the table. A key that fails here is left out of the combination checks.
  void ranges(const Scenario& s) {
    for (const Field& f : scenario_fields()) {
      const double v = f.get(s);
      std::string message;
      if (f.type == FieldType::enumeration || f.type == FieldType::boolean) {
        if (!f.range.contains(v)) message = "enumerator index " + shortest(v) + " has no name";
      } else if (!std::isfinite(v)) {
        message = "value " + shortest(v) + " is not a finite number";
      } else if (!f.range.contains(v)) {
        message = range_message(f, shortest(v));
      }
      if (!message.empty()) {
        bad_.insert(std::string(f.key));
        fail({f.key}, message);
      }
    }
  }

  // A problem about keys[0], involving the other keys; located at the first key that has a
  // location. Skipped when one of the keys already failed its range.
  void fail(std::initializer_list<std::string_view> keys, const std::string& message) {
    SourceLocation at;
    for (std::string_view k : keys) {
      if (keys.size() > 1 && bad_.count(std::string(k))) return;
      if (at.file.empty() && where_) at = where_(std::string(k));
    }
    out.push_back({std::string(*keys.begin()), message, at});
  }

  // Whether a key of this section failed its range.
  bool section_bad(std::string_view section) const {
    for (const std::string& k : bad_)
      if (k.compare(0, section.size() + 1, std::string(section) + ".") == 0) return true;
    return false;
  }

  // Leaves these keys out of the later combination checks (e.g. an empty domain).
  void mark_bad(std::initializer_list<std::string_view> keys) {
    for (std::string_view k : keys) bad_.insert(std::string(k));
  }

  std::vector<Problem> out;

 private:
  const KeyLocator& where_;
  std::set<std::string> bad_;
};

void check_geometry(const Scenario& s, Checker& c) {
  const Geometry& g = s.geometry;
  const bool plane = g.dims >= 2;
  if (!(g.x_max > g.x_min)) {
    c.fail({"geometry.x_max", "geometry.x_min"},
           "value " + num(g.x_max) + " must be > geometry.x_min = " + num(g.x_min) + " [m]");
    c.mark_bad({"geometry.x_max", "geometry.x_min"});
  }
  if (plane && !(g.y_max > g.y_min)) {
    c.fail({"geometry.y_max", "geometry.y_min"},
           "value " + num(g.y_max) + " must be > geometry.y_min = " + num(g.y_min) + " [m]");
    c.mark_bad({"geometry.y_max", "geometry.y_min"});
  }

  // The users' segment (line) or disc (plane) lies inside the domain.
  const Users& u = s.users;
  const double r = 0.5 * u.extent;
  auto inside = [](double a, double b, double lo, double hi) { return a >= lo && b <= hi; };
  const bool shorthand = u.hotspots.empty() && u.map.file.empty();
  if (shorthand && !inside(u.center_x - r, u.center_x + r, g.x_min, g.x_max))
    c.fail({"users.center_x", "users.extent", "geometry.x_min", "geometry.x_max"},
           "the user area spans x in [" + num(u.center_x - r) + ", " + num(u.center_x + r) +
               "] m (users.center_x -/+ users.extent / 2); it must lie inside the domain [" +
               num(g.x_min) + ", " + num(g.x_max) + "] m");
  if (shorthand && plane && !inside(u.center_y - r, u.center_y + r, g.y_min, g.y_max))
    c.fail({"users.center_y", "users.extent", "geometry.y_min", "geometry.y_max"},
           "the user area spans y in [" + num(u.center_y - r) + ", " + num(u.center_y + r) +
               "] m (users.center_y -/+ users.extent / 2); it must lie inside the domain [" +
               num(g.y_min) + ", " + num(g.y_max) + "] m");
  if (!(u.height < g.altitude))
    c.fail({"users.height", "geometry.altitude"},
           "value " + num(u.height) + " must be below geometry.altitude = " + num(g.altitude) +
               " [m]");

  const InitialDensity& m = s.initial;
  if (!(m.mean_x >= g.x_min && m.mean_x <= g.x_max))
    c.fail({"initial.mean_x", "geometry.x_min", "geometry.x_max"},
           "value " + num(m.mean_x) + " must lie inside the domain [" + num(g.x_min) + ", " +
               num(g.x_max) + "] [m]");
  if (plane && !(m.mean_y >= g.y_min && m.mean_y <= g.y_max))
    c.fail({"initial.mean_y", "geometry.y_min", "geometry.y_max"},
           "value " + num(m.mean_y) + " must lie inside the domain [" + num(g.y_min) + ", " +
               num(g.y_max) + "] [m]");
}

// Hotspots: sizes, shares summing to 1, each support inside the domain; a map's shape.
void check_layout(const Scenario& s, Checker& c) {
  const Geometry& g = s.geometry;
  const Users& u = s.users;
  const bool plane = g.dims >= 2;
  if (!(g.x_max > g.x_min) || (plane && !(g.y_max > g.y_min))) return;  // reported above
  double sum = 0.0;
  for (std::size_t k = 0; k < u.hotspots.size(); ++k) {
    const Hotspot& h = u.hotspots[k];
    const std::string key = "users.hotspots[" + std::to_string(k) + "]";
    sum += h.share;
    const bool gauss = h.shape == HotspotShape::gaussian;
    const double r = hotspot_radius(h);
    const std::string what = gauss ? "its support (centre -/+ " + num(kGaussianCut) + " std)"
                                   : "its extent (centre -/+ extent / 2)";
    auto side = [&](const char* axis, double centre, double lo, double hi) {
      if (centre - r >= lo && centre + r <= hi) return;
      const std::string at = key + ".center_" + axis;
      c.fail({at, key}, "hotspot " + std::to_string(k) + " spans " + axis + " in [" +
                            num(centre - r) + ", " + num(centre + r) + "] m by " + what +
                            "; it must lie inside the domain [" + num(lo) + ", " + num(hi) +
                            "] m: move it or shrink it");
    };
    side("x", h.center_x, g.x_min, g.x_max);
    if (plane) side("y", h.center_y, g.y_min, g.y_max);
  }
  if (!u.hotspots.empty() && std::abs(sum - 1.0) > 1e-9)
    c.fail({"users.hotspots"}, "the hotspots' shares sum to " + num(sum) +
                                   "; they must sum to 1 (each is the share of the users)");
  if (!u.map.file.empty() && !plane && u.map.cols != 1)
    c.fail({"users.map"}, "the map '" + u.map.file + "' has " + std::to_string(u.map.cols) +
                              " columns; on the line (geometry.dims = 1) it is one column, one "
                              "value per x cell");
}

// The phrases of check_channel's two messages, which outside_channel_model() recognises.
constexpr const char* kAltitudeRange = " model's range ";
constexpr const char* kDistanceRange = " model holds for d2D <= ";

void check_channel(const Scenario& s, Checker& c) {
  const ChannelValidity& v = channel_validity(s.channel.scenario);
  const std::string model = std::string("3GPP ") + v.name;
  const double h = s.geometry.altitude;
  if (!(h > v.altitude_min && h <= v.altitude_max))
    c.fail({"geometry.altitude", "channel.scenario"},
           "value " + num(h) + " is outside the " + model + kAltitudeRange + num(v.altitude_min) +
               " < h <= " + num(v.altitude_max) + " [m]");
  const FarthestLink far = farthest_link(s);
  if (!(far.d2d <= v.d2d_max))
    c.fail({far.key, "geometry.x_max", "geometry.x_min", "users.center_x", "users.extent"},
           "the largest horizontal UAV-user distance over the domain and the user area is " +
               approx(far.d2d) + " m; the " + model + kDistanceRange + num(v.d2d_max) + " m");
}

// The grid: dx divides each side into a whole number of cells, and not too few or too many.
void check_side(Checker& c, double dx, double lo, double hi, const char* side) {
  const double length = hi - lo;
  const double n = length / dx;
  if (!whole(n))
    c.fail({"mfg.dx", "geometry.x_min", "geometry.x_max"},
           "value " + num(dx) + " divides the domain length " + num(length) + " m in " + side +
               " into " + approx(n) + " cells; it must give a whole number of cells [m]");
  else if (std::round(n) < kMinCells)
    c.fail({"mfg.dx", "geometry.x_min", "geometry.x_max"},
           "value " + num(dx) + " gives " + approx(std::round(n)) +
               " cells over the domain length " + num(length) + " m in " + side + "; at least " +
               num(kMinCells) + " are needed [m]");
}

void check_grid(const Scenario& s, Checker& c) {
  const Geometry& g = s.geometry;
  const bool plane = g.dims >= 2;
  if (s.mfg.velocity_storage == VelocityStorage::single_precision &&
      (!plane || s.mfg.iteration != Iteration::anderson))
    c.fail({"mfg.velocity_storage", plane ? "mfg.iteration" : "geometry.dims"},
           std::string("value single applies to the plane's Anderson iteration, which mixes the "
                       "control at coarse levels; ") +
               (plane ? "mfg.iteration is picard" : "this is the line") + ": use double or auto");
  if (!(g.x_max > g.x_min) || (plane && !(g.y_max > g.y_min))) return;  // reported above
  const double dx = s.mfg.dx;
  check_side(c, dx, g.x_min, g.x_max, "x");
  if (plane) check_side(c, dx, g.y_min, g.y_max, "y");
  if (s.mfg.coarse_grids > 0) {
    // The coarsest grid of the continuation has cells of 2^k dx (rounded to tile the side).
    const double coarse = dx * std::ldexp(1.0, s.mfg.coarse_grids);
    for (double length : {g.x_max - g.x_min, plane ? g.y_max - g.y_min : g.x_max - g.x_min})
      if (std::round(length / coarse) < kMinCells) {
        c.fail({"mfg.coarse_grids", "mfg.dx"},
               "value " + std::to_string(s.mfg.coarse_grids) + " makes the coarsest grid's cells " +
                   num(coarse) + " m, which leaves " + approx(std::round(length / coarse)) +
                   " cells over a side of " + num(length) + " m; at least " + num(kMinCells) +
                   " are needed: lower mfg.coarse_grids");
        break;
      }
  }
  const double cells =
      std::round((g.x_max - g.x_min) / dx) * (plane ? std::round((g.y_max - g.y_min) / dx) : 1.0);
  if (cells > kMaxCells)
    c.fail({"mfg.dx", "geometry.x_min", "geometry.x_max"},
           "value " + num(dx) + " gives " + approx(cells) + " cells; at most " + approx(kMaxCells) +
               " are allowed [m]");
}

// A time step fits a whole number of times into the horizon.
void check_step(const Scenario& s, Checker& c, std::string_view key, double dt) {
  const double n = s.horizon / dt;
  if (!(dt <= s.horizon))
    c.fail({key, "time.horizon"},
           "value " + num(dt) + " is longer than time.horizon = " + num(s.horizon) + " [s]");
  else if (!whole(n))
    c.fail({key, "time.horizon"}, "value " + num(dt) + " gives time.horizon / dt = " + approx(n) +
                                      " steps; it must be a whole number of steps [s]");
}

// `cucker_smale` control: the explicit alignment step contracts every velocity mode only when
// dt K_a psi(0) <= 1 (psi(0) = gamma^beta bounds the kernel). The exact O(N^2) sums are refused
// above kCuckerSmaleMaxUavs; the mesh sums the alignment on the line only, and not the singular
// repulsion.
void check_cucker_smale(const Scenario& s, Checker& c) {
  if (s.sim.control != ControlMode::cucker_smale) return;
  const double rate = s.sim.dt * s.sim.cs_alignment * std::pow(s.mfg.gamma, s.mfg.beta);
  if (!(rate <= 1.0))
    c.fail({"sim.cs_alignment", "sim.dt", "mfg.gamma", "mfg.beta"},
           "value " + num(s.sim.cs_alignment) +
               " gives sim.dt * K_a * mfg.gamma^mfg.beta = " + approx(rate) +
               "; the explicit alignment step needs at most 1: lower sim.cs_alignment or "
               "sim.dt");
  const bool many = s.geometry.num_uavs > kCuckerSmaleMaxUavs;
  const CsMethod m = s.sim.cs_method;
  if (m == CsMethod::mesh || (m == CsMethod::automatic && many)) {
    const std::string why = m == CsMethod::mesh
                                ? std::string("sim.cs_method = mesh")
                                : "above " + std::to_string(kCuckerSmaleMaxUavs) +
                                      " UAVs sim.cs_method = auto takes the mesh, which";
    if (s.geometry.dims != 1)
      c.fail({"sim.cs_method", "geometry.dims", "geometry.num_uavs"},
             "value " + std::string(m == CsMethod::mesh ? "mesh" : "auto") + ": " + why +
                 " sums the alignment on the line only; in the plane fly at most " +
                 std::to_string(kCuckerSmaleMaxUavs) + " UAVs with exact sums");
    if (s.sim.cs_repulsion != 0.0)
      c.fail({"sim.cs_method", "sim.cs_repulsion"},
             "value " + std::string(m == CsMethod::mesh ? "mesh" : "auto") + ": " + why +
                 " has no singular repulsion; set sim.cs_repulsion: 0, or fly at most " +
                 std::to_string(kCuckerSmaleMaxUavs) + " UAVs with exact sums");
  }
  if (m == CsMethod::exact && many)
    c.fail({"geometry.num_uavs", "sim.cs_method"},
           "value " + std::to_string(s.geometry.num_uavs) + " is above the " +
               std::to_string(kCuckerSmaleMaxUavs) +
               " UAVs that sim.cs_method = exact flies (its sums over all pairs are O(N^2) per "
               "step); on the line set sim.cs_method: mesh or auto");
}

// User types (docs/model.md section 6, "Types"): hotspot types need hotspots, bins a layout with
// spread along x and bins at least one solver cell wide; a sorted pairing would tie the types to
// the UAVs' initial positions, which the game's initial densities (pi_k m_0) do not.
void check_types(const Scenario& s, Checker& c) {
  const Users& u = s.users;
  if (u.types == UserTypes::one) return;
  const char* name = u.types == UserTypes::hotspot ? "hotspot" : "bins";
  if (u.pairing == Pairing::sorted)
    c.fail(
        {"users.pairing", "users.types"},
        std::string("value sorted pairs UAVs and users by x-rank, which ties a UAV's type to its "
                    "initial position; with users.types: ") +
            name + " use random (each type then starts from pi_k times the initial density)");
  if (u.types == UserTypes::hotspot && u.hotspots.empty()) {
    c.fail({"users.types"},
           "value hotspot makes a type of each entry of users.hotspots, and this layout lists none "
           "(it is the shorthand users.center_x/extent or a users.map): list the hotspots, or use "
           "users.types: bins");
    return;
  }
  if (u.types != UserTypes::bins || c.section_bad("users")) return;
  const TypePartition p = type_partition(s);
  if (!(p.support_hi - p.support_lo > s.mfg.dx)) {
    c.fail({"users.types"},
           "value bins splits the users into users.type_count bins along x, and this layout has "
           "no spread along x (every user at one point: users.extent = 0 or point-like hotspots); "
           "give the users an extent, or use users.types: one");
    return;
  }
  double narrowest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < p.count(); ++k) {
    const double lo = k == 0 ? p.support_lo : p.edges[k];
    const double hi = k + 1 == p.count() ? p.support_hi : p.edges[k + 1];
    narrowest = std::min(narrowest, hi - lo);
  }
  if (narrowest < s.mfg.dx)
    c.fail({"users.type_count", "mfg.dx"},
           "value " + std::to_string(u.type_count) +
               " makes the narrowest bin of equal user mass " + approx(narrowest) +
               " m wide, less than a solver cell (mfg.dx = " + num(s.mfg.dx) +
               " m), so the grid cannot resolve the types; use fewer bins or a finer mfg.dx");
}

// A rotary airframe's physics (flight_model.hpp): a loiter it can fly, a power curve the game's
// minimisation can take. Skipped when one of its keys failed its range.
void check_airframe(const Scenario& s, Checker& c) {
  if (s.airframe.model == AirframeModel::kinetic || c.section_bad("airframe")) return;
  const FlightModel f(s.airframe, s.costs.a_m);
  for (const AirframeProblem& p : f.problems()) c.fail({p.key}, p.message);
}

}  // namespace

std::vector<Problem> validate(const Scenario& s, const KeyLocator& where) {
  Checker c(where);
  c.ranges(s);
  check_geometry(s, c);
  check_layout(s, c);
  check_channel(s, c);
  check_grid(s, c);
  check_step(s, c, "mfg.dt", s.mfg.dt);
  if (s.mfg.dt > 0.0 && s.horizon > 0.0 && s.mfg.table_every >= 1 && whole(s.horizon / s.mfg.dt)) {
    const long steps = std::lround(s.horizon / s.mfg.dt);
    if (steps % s.mfg.table_every != 0)
      c.fail({"mfg.table_every", "mfg.dt", "time.horizon"},
             "value " + std::to_string(s.mfg.table_every) + " does not divide the " +
                 std::to_string(steps) +
                 " solver steps (time.horizon / mfg.dt); the table's levels must include T");
  }
  check_step(s, c, "sim.dt", s.sim.dt);
  if (s.costs.w_e == 0.0 && s.costs.w_f == 0.0)
    c.fail({"costs.w_f", "costs.w_e"},
           "costs.w_e and costs.w_f are both 0: no cost term fixes the control (the denominator "
           "of Proposition 1 vanishes)");
  if (s.sim.collision_engine == CollisionEngine::sort && s.geometry.dims >= 2)
    c.fail({"sim.collision_engine", "geometry.dims"},
           "value sort counts pairs on the line only (geometry.dims = 1); in the plane use grid, "
           "auto, fcl or brute");
  check_cucker_smale(s, c);
  check_airframe(s, c);
  check_types(s, c);
  return std::move(c.out);
}

std::vector<Problem> validate(const Scenario& s) { return validate(s, KeyLocator{}); }

bool outside_channel_model(const Problem& p) {
  return p.message.find(" the 3GPP ") != std::string::npos &&
         (p.message.find(kAltitudeRange) != std::string::npos ||
          p.message.find(kDistanceRange) != std::string::npos);
}

}  // namespace mfswarm
