// Writer and reader of the policy layout (policy_file.hpp).
#include "mfswarm/io/policy_file.hpp"

#include <algorithm>
#include <memory>

#include "mfswarm/core/error.hpp"
#include "mfswarm/core/thread_team.hpp"
#include "mfswarm/io/atomic.hpp"
#include "mfswarm/io/floor_attributes.hpp"
#include "mfswarm/io/layout.hpp"
#include "mfswarm/policy/storage.hpp"

namespace mfswarm::io {
namespace {

// Shapes of the fields: vector fields carry `dims` components innermost, only on the plane.
struct Shapes {
  std::vector<hsize_t> vector_field, scalar_field, space, time;
};

Shapes shapes_of(int dims, const UniformAxis& t, const UniformAxis& x, const UniformAxis& y) {
  const hsize_t nt = static_cast<hsize_t>(t.size), nx = static_cast<hsize_t>(x.size);
  if (dims == 2) {
    const hsize_t ny = static_cast<hsize_t>(y.size);
    return {{nt, nx, ny, 2}, {nt, nx, ny}, {nx, ny}, {nt}};
  }
  return {{nt, nx}, {nt, nx}, {nx}, {nt}};
}

SolveStatus parse_status(const h5::Group& g, const std::string& text) {
  for (SolveStatus s : {SolveStatus::converged, SolveStatus::not_converged, SolveStatus::diverged})
    if (text == to_string(s)) return s;
  throw InputError(g.path() + " attribute 'status'",
                   "is '" + text + "'; expected converged, not_converged or diverged",
                   SourceLocation{g.file(), 0, 0});
}

// The levels 0, k, 2k, ... of a per-level field (`level` values each), converted to T, split
// over the writer's threads by level. The buffer is left unzeroed so that its pages are first
// touched in parallel: a serial zero fill was a tenth of a second per field at dx = 2 m.
template <class T>
std::unique_ptr<T[]> every_kth_level(const std::vector<double>& v, int k, std::size_t level,
                                     std::size_t kept_levels) {
  std::unique_ptr<T[]> out(new T[kept_levels * level]);
  ThreadTeam team(h5::compression_threads());
  team.each([&](int t) {
    const std::size_t threads = static_cast<std::size_t>(team.size());
    for (std::size_t j = kept_levels * t / threads; j < kept_levels * (t + 1) / threads; ++j) {
      const double* src = v.data() + j * static_cast<std::size_t>(k) * level;
      std::transform(src, src + level, out.get() + j * level,
                     [](double x) { return static_cast<T>(x); });
    }
  });
  return out;
}

}  // namespace

namespace {

// How write_policy stores the fields, for the group's description.
constexpr const char* kStoredLevels =
    "the fields are stored on every time_stride-th level of the solver's time step "
    "solver_time_step [s] and are interpolated linearly in time between them";

// The attributes shared by the full table and its overview; `stored` says how the fields are kept.
std::vector<Attribute> policy_attributes(const PolicyTable& t, const std::string& stored) {
  std::vector<Attribute> a{{"dims", std::int64_t{t.dims}},
                           {"status", std::string(to_string(t.report.status))},
                           {"iterations", std::int64_t{t.report.iterations}},
                           {"config", t.config_yaml},
                           {"a_m", t.a_m},
                           {"w_e", t.w_e},
                           {"rate_unit", t.rate_unit},
                           {"solver_time_step", t.time.step}};
  if (t.rate_best > 0.0) {
    EnergyFloor f;
    f.rate_best = t.rate_best;
    f.energy_floor = t.energy_floor;
    f.hover_floor = t.hover_floor > 0.0 ? t.hover_floor : t.energy_floor;
    f.loiter_rate_best = t.loiter_rate_best;
    f.loiter_floor = t.loiter_floor;
    for (Attribute& x : energy_floor_attributes(f)) a.push_back(std::move(x));
  }
  a.push_back({"description",
               "mean-field policy table; Proposition 1 with a UAV's own rate R [bit/s]: "
               "v = (flock_q - grad_psi) / (a_m * w_e * rate_unit / R + flock_s); "
               "a_m [kg], w_e [-], rate_unit [bit/s]; " +
                   stored});
  return a;
}

void write_solver(const h5::Group& g, const PolicyTable& t, int compression) {
  const h5::Group solver = g.create_group("solver");
  solver.set_string("status", to_string(t.report.status));
  solver.set_int("iterations", t.report.iterations);
  solver.set_string("initial_guess", t.report.initial_guess);
  solver.set_double("seconds", t.report.seconds);
  const std::size_t n = t.report.residual_density.size();
  if (t.report.residual_velocity.size() != n)
    solver.fail("residual_velocity holds " + std::to_string(t.report.residual_velocity.size()) +
                " values, residual_density " + std::to_string(n));
  const h5::Dataset iteration =
      write_index_axis(solver, "iteration", n, 1, "fixed-point iteration, counted from 1");
  solver
      .write("residual_density", {n}, t.report.residual_density,
             {"1", "relative change of m per fixed-point iteration", compression})
      .attach_scale(iteration, 0);
  solver
      .write("residual_velocity", {n}, t.report.residual_velocity,
             {"1", "relative change of v per fixed-point iteration", compression})
      .attach_scale(iteration, 0);
  write_profile(g, t.report.profile, compression);
}

std::vector<h5::Dataset> write_space_axes(const h5::Group& g, const PolicyTable& t) {
  std::vector<h5::Dataset> scales;
  scales.push_back(write_axis(g, "x", t.space[0], "m", "cell centres along x"));
  if (t.dims == 2) scales.push_back(write_axis(g, "y", t.space[1], "m", "cell centres along y"));
  return scales;
}

// R-bar over the space axes, with their scales attached.
void write_expected_rate(const h5::Group& g, const PolicyTable& t,
                         const std::vector<hsize_t>& shape,
                         const std::vector<h5::Dataset>& space_scales, int compression) {
  const h5::Dataset rate =
      g.write("expected_rate", shape, t.expected_rate,
              {"bit/s", "expected rate over users, LOS state, shadowing and fading", compression});
  for (unsigned k = 0; k < space_scales.size(); ++k) rate.attach_scale(space_scales[k], k);
}

// Several user types (PolicyTable::types): a `type` axis with each type's name, users and mass,
// and each type's fields over (type, time, space...[, component]) on the kept levels, written one
// field at a time (each gathered into one buffer of K slices).
void write_types(const h5::Group& g, const PolicyTable& t, int stride, int compression) {
  const std::size_t K = t.types.size();
  if (K == 0) return;
  std::vector<std::int64_t> index(K);
  std::vector<std::string> names, users;
  std::vector<double> mass;
  for (std::size_t k = 0; k < K; ++k) {
    index[k] = static_cast<std::int64_t>(k);
    names.push_back(t.types[k].name);
    users.push_back(t.types[k].users);
    mass.push_back(t.types[k].mass);
  }
  const h5::Dataset type = g.write("type", {K}, index, {"1", "user type (users.types)", 0});
  type.make_scale("type");
  g.write_strings("type_name", names, {"none", "each type's name", 0}).attach_scale(type, 0);
  g.write_strings("type_users", users, {"none", "which users each type holds", 0})
      .attach_scale(type, 0);
  g.write("type_mass", {K}, mass, {"1", "each type's share pi_k of the UAVs", 0})
      .attach_scale(type, 0);
  const int kept = (t.time.size - 1) / stride + 1;
  std::vector<hsize_t> space{static_cast<hsize_t>(t.space[0].size)};
  if (t.dims == 2) space.push_back(static_cast<hsize_t>(t.space[1].size));
  const std::size_t cells = t.dims == 2 ? space[0] * space[1] : space[0];
  const std::string comp = t.dims == 2 ? "; last dimension: components (x, y)" : "";
  struct Field {
    const char* name;
    std::vector<double> PolicyType::*values;
    int per_cell;  // values per cell and level
    bool timed;
    const char* units;
    std::string description;
  };
  const Field fields[] = {
      {"type_velocity", &PolicyType::velocity, t.dims, true, "m/s",
       "each type's equilibrium control v*_k(t, z)" + comp},
      {"type_grad_psi", &PolicyType::grad_psi, t.dims, true, "cost/m",
       "gradient of each type's value function" + comp},
      {"type_density", &PolicyType::density, 1, true, t.dims == 2 ? "1/m^2" : "1/m",
       "each type's density m_k(t, z), integrating to its mass pi_k"},
      {"type_value", &PolicyType::value, 1, true, "cost*s", "each type's value function psi_k"},
      {"type_expected_rate", &PolicyType::expected_rate, 1, false, "bit/s",
       "each type's expected rate R-bar_k, averaged over its own users"}};
  std::vector<double> buf;
  for (const Field& f : fields) {
    const std::size_t level = cells * static_cast<std::size_t>(f.per_cell);
    const std::size_t levels = f.timed ? static_cast<std::size_t>(kept) : 1;
    buf.resize(K * levels * level);
    for (std::size_t k = 0; k < K; ++k) {
      const std::vector<double>& v = t.types[k].*f.values;
      const std::size_t have = f.timed ? static_cast<std::size_t>(t.time.size) * level : level;
      if (v.size() != have)
        g.fail(f.name, "type " + std::to_string(k) + " holds " + std::to_string(v.size()) +
                           " values, the table's axes need " + std::to_string(have));
      for (std::size_t j = 0; j < levels; ++j)
        std::copy_n(v.data() + j * static_cast<std::size_t>(stride) * level, level,
                    buf.data() + (k * levels + j) * level);
    }
    std::vector<hsize_t> shape{K};
    if (f.timed) shape.push_back(static_cast<hsize_t>(kept));
    shape.insert(shape.end(), space.begin(), space.end());
    if (f.per_cell == 2) shape.push_back(2);
    const h5::Dataset d = g.write(f.name, shape, buf, {f.units, f.description, compression});
    unsigned axis = 0;
    d.attach_scale(type, axis++);
    if (f.timed) d.attach_scale(g.open_dataset("time"), axis++);
    d.attach_scale(g.open_dataset("x"), axis++);
    if (t.dims == 2) d.attach_scale(g.open_dataset("y"), axis++);
    if (f.per_cell == 2) d.attach_scale(g.open_dataset("component"), axis++);
  }
}

// The types written by write_types (none when the file has no `type` axis); `all` reads every
// field, else only the velocity and the expected rate (what a flight needs).
void read_types(const h5::Group& g, PolicyTable& t, bool all) {
  if (!g.has_dataset("type")) return;
  const std::vector<std::string> names = g.open_dataset("type_name").read_strings();
  const std::vector<std::string> users = g.open_dataset("type_users").read_strings();
  const std::size_t K = names.size();
  const std::vector<double> mass = read_doubles(g, "type_mass", {K});
  std::vector<hsize_t> space{static_cast<hsize_t>(t.space[0].size)};
  if (t.dims == 2) space.push_back(static_cast<hsize_t>(t.space[1].size));
  const std::size_t cells = t.dims == 2 ? space[0] * space[1] : space[0];
  const std::size_t nt = static_cast<std::size_t>(t.time.size);
  t.types.assign(K, {});
  auto split = [&](const char* name, std::vector<double> PolicyType::*member, int per_cell,
                   bool timed) {
    std::vector<hsize_t> shape{K};
    if (timed) shape.push_back(nt);
    shape.insert(shape.end(), space.begin(), space.end());
    if (per_cell == 2) shape.push_back(2);
    const std::vector<double> v = read_doubles(g, name, shape);
    const std::size_t slice = (timed ? nt : 1) * cells * static_cast<std::size_t>(per_cell);
    for (std::size_t k = 0; k < K; ++k)
      t.types[k].*member =
          std::vector<double>(v.begin() + static_cast<std::ptrdiff_t>(k * slice),
                              v.begin() + static_cast<std::ptrdiff_t>((k + 1) * slice));
  };
  for (std::size_t k = 0; k < K; ++k) {
    t.types[k].name = names[k];
    t.types[k].users = users[k];
    t.types[k].mass = mass[k];
  }
  split("type_velocity", &PolicyType::velocity, t.dims, true);
  split("type_expected_rate", &PolicyType::expected_rate, 1, false);
  if (!all) return;
  split("type_grad_psi", &PolicyType::grad_psi, t.dims, true);
  split("type_density", &PolicyType::density, 1, true);
  split("type_value", &PolicyType::value, 1, true);
}

}  // namespace

PolicyLayout policy_layout(const PolicyTable& t, int time_stride) {
  const int stride = std::max(1, time_stride);
  PolicyLayout l;
  l.attributes = policy_attributes(t, kStoredLevels);
  l.attributes.push_back({"time_stride", std::int64_t{stride}});
  const UniformAxis kept{t.time.origin, t.time.step * stride, (t.time.size - 1) / stride + 1};
  l.axes.push_back({"time", kept, false, "s", "time levels of the table"});
  l.axes.push_back({"x", t.space[0], false, "m", "cell centres along x"});
  std::vector<std::string> space{"x"};
  if (t.dims == 2) {
    l.axes.push_back({"y", t.space[1], false, "m", "cell centres along y"});
    l.axes.push_back(
        {"component", UniformAxis{0.0, 1.0, 2}, true, "1", "vector component: 0 = x, 1 = y"});
    space.push_back("y");
  }
  std::vector<std::string> scalar{"time"}, vector;
  scalar.insert(scalar.end(), space.begin(), space.end());
  vector = scalar;
  if (t.dims == 2) vector.push_back("component");
  const std::string comp = t.dims == 2 ? "; last dimension: components (x, y)" : "";
  l.arrays = {
      {"velocity", vector, &t.velocity, "m/s", "equilibrium control v*(t, z)" + comp},
      {"grad_psi", vector, &t.grad_psi, "cost/m", "gradient of the value function" + comp},
      {"flock_q", vector, &t.flock_q, "cost*s/m",
       "2 w_f Q(t, z), Q = int m(y) v(y) / K(z - y) dy" + comp},
      {"flock_s", scalar, &t.flock_s, "cost*s^2/m^2", "2 w_f S(t, z), S = int m(y) / K(z - y) dy"},
      {"density", scalar, &t.density, t.dims == 2 ? "1/m^2" : "1/m",
       "mean-field density m(t, z), integrates to 1"},
      {"value", scalar, &t.value, "cost*s", "value function psi(t, z)"},
      {"expected_rate", space, &t.expected_rate, "bit/s",
       "expected rate over users, LOS state, shadowing and fading"},
      {"collision_fraction",
       {"time"},
       &t.collision_fraction,
       "1",
       "mean-field collision fraction int int m m 1(|z - y| < d_s)"}};
  return l;
}

void write_policy(const h5::Group& g, const PolicyTable& t, int compression) {
  write_policy(g, t, compression, storage_for(t));
}

void write_policy(const h5::Group& g, const PolicyTable& t, int compression,
                  const PolicyStorage& storage) {
  const int stride = std::max(1, storage.time_stride);
  if ((t.time.size - 1) % stride != 0)
    g.fail("time_stride " + std::to_string(stride) + " does not divide the " +
           std::to_string(t.time.size - 1) + " time steps of the table");
  const PolicyLayout layout = policy_layout(t, stride);
  write_attributes(g, layout.attributes);
  std::vector<std::pair<std::string, h5::Dataset>> scales;
  for (const PolicyAxis& a : layout.axes)
    scales.emplace_back(a.name, a.index ? write_index_axis(g, a.name, a.axis.size, 0, a.description)
                                        : write_axis(g, a.name, a.axis, a.units, a.description));
  auto axis_of = [&](const std::string& name) -> std::size_t {
    for (std::size_t k = 0; k < scales.size(); ++k)
      if (scales[k].first == name) return k;
    g.fail("the layout names an axis '" + name + "' it does not have");
  };

  // An array over its axes: a field over (t, space...) on the kept levels, in single precision
  // where the storage asks for it and every value fits; the scales attached in order.
  for (const PolicyArray& a : layout.arrays) {
    std::vector<hsize_t> shape;
    for (const std::string& d : a.dims)
      shape.push_back(static_cast<hsize_t>(layout.axes[axis_of(d)].axis.size));
    const bool timed = a.dims.front() == "time";
    std::size_t level = 1;  // values per time level (all values when untimed)
    for (std::size_t k = timed ? 1 : 0; k < shape.size(); ++k) level *= shape[k];
    const std::size_t levels = timed ? static_cast<std::size_t>(t.time.size) : 1;
    if (a.values->size() != levels * level)
      g.fail(a.name, "holds " + std::to_string(a.values->size()) +
                         " values, the table's axes need " + std::to_string(levels * level));
    const bool single = timed && a.dims.size() > 1 && storage.single_precision &&
                        fits_float(*a.values, h5::compression_threads());
    const h5::DatasetOptions options{a.units, a.description, compression};
    const std::size_t kept = timed ? static_cast<std::size_t>(shape[0]) : 1;
    const h5::Dataset d =
        single ? g.write(a.name, shape,
                         every_kth_level<float>(*a.values, stride, level, kept).get(), options)
        : (stride == 1 || !timed)
            ? g.write(a.name, shape, *a.values, options)
            : g.write(a.name, shape, every_kth_level<double>(*a.values, stride, level, kept).get(),
                      options);
    for (unsigned k = 0; k < a.dims.size(); ++k)
      d.attach_scale(scales[axis_of(a.dims[k])].second, k);
  }
  write_types(g, t, stride, compression);
  write_solver(g, t, compression);
}

void write_policy_overview(const h5::Group& g, const PolicyTable& t, int compression,
                           int max_time_levels) {
  write_attributes(g, policy_attributes(t,
                                        "an overview: only the density, at every time_stride-th "
                                        "level"));
  const int nt = t.time.size;
  const int stride = std::max(1, (nt - 1 + max_time_levels - 2) / std::max(1, max_time_levels - 1));
  const int levels = (nt - 1) / stride + 1;
  g.set_int("overview", 1);
  g.set_int("time_stride", stride);
  const UniformAxis coarse{t.time.origin, t.time.step * stride, levels};
  const h5::Dataset time =
      write_axis(g, "time", coarse, "s", "every time_stride-th time level of the solved table");
  const std::vector<h5::Dataset> space_scales = write_space_axes(g, t);
  const std::size_t cells = t.density.size() / static_cast<std::size_t>(std::max(nt, 1));
  std::vector<float> density;  // for the eye: single precision halves the file
  std::vector<double> collision;
  for (int k = 0; k < levels; ++k) {
    const std::size_t row = static_cast<std::size_t>(k) * stride;
    for (std::size_t i = row * cells; i < (row + 1) * cells; ++i)
      density.push_back(static_cast<float>(t.density[i]));
    collision.push_back(t.collision_fraction[row]);
  }
  const Shapes sh = shapes_of(t.dims, coarse, t.space[0], t.space[1]);
  const h5::Dataset d = g.write(
      "density", sh.scalar_field, density,
      {t.dims == 2 ? "1/m^2" : "1/m",
       "mean-field density m(t, z) at every time_stride-th level, integrates to 1", compression});
  d.attach_scale(time, 0);
  for (unsigned i = 0; i < space_scales.size(); ++i) d.attach_scale(space_scales[i], i + 1);
  write_expected_rate(g, t, sh.space, space_scales, compression);
  g.write("collision_fraction", sh.time, collision,
          {"1", "mean-field collision fraction int int m m 1(|z - y| < d_s)", compression})
      .attach_scale(time, 0);
  write_solver(g, t, compression);
}

PolicyTable read_policy(const h5::Group& g, PolicyFields fields) {
  if (g.has_attribute("overview"))
    throw InputError(g.path(),
                     "holds only the density overview of a sweep point's policy, not the table; "
                     "run the sweep with --keep-policies to keep the full tables",
                     SourceLocation{g.file(), 0, 0});
  PolicyTable t;
  t.fields = fields;
  t.dims = static_cast<int>(g.get_int("dims"));
  if (t.dims != 1 && t.dims != 2)
    throw InputError(g.path() + " attribute 'dims'",
                     "is " + std::to_string(t.dims) + "; a policy has 1 or 2 dimensions",
                     SourceLocation{g.file(), 0, 0});
  t.report.status = parse_status(g, g.get_string("status"));
  t.report.iterations = static_cast<int>(g.get_int("iterations"));
  t.config_yaml = g.get_string("config");
  t.a_m = g.get_double("a_m");
  t.w_e = g.get_double("w_e");
  t.rate_unit = g.get_double("rate_unit");
  {
    const EnergyFloor f = read_energy_floor(g);
    t.rate_best = f.rate_best;
    t.energy_floor = f.energy_floor;
    t.hover_floor = f.hover_floor;
    t.loiter_rate_best = f.loiter_rate_best;
    t.loiter_floor = f.loiter_floor;
  }

  t.time = read_axis(g, "time");
  t.space[0] = read_axis(g, "x");
  if (t.dims == 2) t.space[1] = read_axis(g, "y");
  const Shapes sh = shapes_of(t.dims, t.time, t.space[0], t.space[1]);
  t.velocity = read_doubles(g, "velocity", sh.vector_field);
  if (fields == PolicyFields::all) {
    t.grad_psi = read_doubles(g, "grad_psi", sh.vector_field);
    t.flock_q = read_doubles(g, "flock_q", sh.vector_field);
    t.flock_s = read_doubles(g, "flock_s", sh.scalar_field);
    t.density = read_doubles(g, "density", sh.scalar_field);
    t.value = read_doubles(g, "value", sh.scalar_field);
  }
  t.expected_rate = read_doubles(g, "expected_rate", sh.space);
  t.collision_fraction = read_doubles(g, "collision_fraction", sh.time);
  read_types(g, t, fields == PolicyFields::all);

  const h5::Group solver = g.open_group("solver");
  t.report.initial_guess = solver.get_string("initial_guess");
  t.report.seconds = solver.get_double("seconds");
  const h5::Dataset rd = solver.open_dataset("residual_density");
  const h5::Dataset rv = solver.open_dataset("residual_velocity");
  t.report.residual_density = read_doubles(solver, "residual_density", {rd.size()});
  t.report.residual_velocity = read_doubles(solver, "residual_velocity", {rv.size()});
  t.report.profile = read_profile(g);

  // Finiteness and consistency of the whole table, all problems at once.
  const std::vector<std::string> bad = check(t);
  if (!bad.empty()) {
    std::vector<Problem> problems;
    for (const std::string& b : bad)
      problems.push_back({g.path(), "invalid policy: " + b + "; the file is corrupt, solve again",
                          SourceLocation{g.file(), 0, 0}});
    throw InputError(std::move(problems));
  }
  return t;
}

void save_policy_file(const std::string& path, const PolicyTable& table,
                      const Provenance& provenance, int compression) {
  save_policy_file(path, table, provenance, compression, storage_for(table));
}

void write_policy_file(const h5::Group& root, const PolicyTable& table,
                       const Provenance& provenance, int compression,
                       const PolicyStorage& storage) {
  Provenance p = provenance;
  p.config_yaml.clear();  // the policy group writes the table's own `config`
  write_provenance(root, "policy", p);
  write_policy(root, table, compression, storage);
}

void save_policy_file(const std::string& path, const PolicyTable& table,
                      const Provenance& provenance, int compression, const PolicyStorage& storage) {
  write_file_atomically(
      path, [&](h5::File& f) { write_policy_file(f, table, provenance, compression, storage); });
}

PolicyTable load_policy_file(const std::string& path, PolicyFields fields) {
  const h5::File f = h5::File::open_read(path);
  const std::string kind = read_kind(f);
  if (f.has_dataset("velocity")) return read_policy(f, fields);
  if (f.has_group("policy")) return read_policy(f.open_group("policy"), fields);
  throw InputError("/",
                   "is an mfswarm " + kind +
                       " file without a policy; give a file written by `mfswarm solve` "
                       "or `mfswarm run`",
                   SourceLocation{path, 0, 0});
}

}  // namespace mfswarm::io
