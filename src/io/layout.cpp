// Axes as dimension scales, shape-checked reads and the timing profile.
#include "mfswarm/io/layout.hpp"

#include <algorithm>
#include <cmath>

#include "mfswarm/core/error.hpp"

namespace mfswarm::io {

std::string shape_string(const std::vector<hsize_t>& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + ")";
}

void write_attributes(const h5::Node& n, const std::vector<Attribute>& attributes) {
  for (const Attribute& a : attributes) {
    if (const auto* i = std::get_if<std::int64_t>(&a.value))
      n.set_int(a.name, *i);
    else if (const auto* d = std::get_if<double>(&a.value))
      n.set_double(a.name, *d);
    else
      n.set_string(a.name, std::get<std::string>(a.value));
  }
}

h5::Dataset write_axis(const h5::Group& g, const std::string& name, const UniformAxis& axis,
                       const std::string& units, const std::string& description) {
  std::vector<double> points(static_cast<std::size_t>(std::max(axis.size, 0)));
  for (int i = 0; i < axis.size; ++i) points[static_cast<std::size_t>(i)] = axis.at(i);
  h5::Dataset d = g.write(name, {points.size()}, points, {units, description, 0});
  d.set_double("origin", axis.origin);
  d.set_double("step", axis.step);
  d.make_scale(name);
  return d;
}

h5::Dataset write_index_axis(const h5::Group& g, const std::string& name, std::size_t n,
                             std::int64_t first, const std::string& description) {
  std::vector<std::int64_t> indices(n);
  for (std::size_t i = 0; i < n; ++i) indices[i] = first + static_cast<std::int64_t>(i);
  h5::Dataset d = g.write(name, {n}, indices, {"1", description, 0});
  d.make_scale(name);
  return d;
}

h5::Dataset write_component_axis(const h5::Group& g, int dims) {
  return write_index_axis(g, "component", static_cast<std::size_t>(dims), 0,
                          "vector component: 0 = x, 1 = y");
}

UniformAxis read_axis(const h5::Group& g, const std::string& name) {
  const h5::Dataset d = g.open_dataset(name);
  const std::vector<hsize_t> shape = d.shape();
  const SourceLocation where{g.file(), 0, 0};
  if (shape.size() != 1 || shape[0] < 2)
    throw InputError(d.path(),
                     "axis should be 1-D with at least 2 points, has shape " + shape_string(shape) +
                         "; the file is corrupt, write it again",
                     where);
  const std::vector<double> v = d.read_double();
  UniformAxis a;
  a.size = static_cast<int>(v.size());
  const bool exact = d.has_attribute("origin") && d.has_attribute("step");
  a.origin = exact ? d.get_double("origin") : v.front();
  a.step = exact ? d.get_double("step") : (v.back() - v.front()) / (a.size - 1);
  // The points must lie on the axis to round-off (relative to the axis extent).
  const double scale = std::abs(a.step) * a.size + std::abs(a.origin);
  for (int i = 0; i < a.size; ++i)
    if (!(std::abs(v[static_cast<std::size_t>(i)] - a.at(i)) <= 1e-9 * scale))
      throw InputError(d.path(),
                       "axis is not uniform (point " + std::to_string(i) +
                           " is off the grid) or holds a non-finite value; the file is "
                           "corrupt, write it again",
                       where);
  if (!(a.step > 0.0))
    throw InputError(d.path(), "axis must increase; the file is corrupt, write it again", where);
  return a;
}

namespace {
h5::Dataset open_shaped(const h5::Group& g, const std::string& name,
                        const std::vector<hsize_t>& shape) {
  h5::Dataset d = g.open_dataset(name);
  const std::vector<hsize_t> got = d.shape();
  if (got != shape)
    throw InputError(d.path(),
                     "has shape " + shape_string(got) + " but the file's axes need " +
                         shape_string(shape) +
                         "; the file is corrupt or mixes two layouts, write it again",
                     SourceLocation{g.file(), 0, 0});
  return d;
}
}  // namespace

std::vector<double> read_doubles(const h5::Group& g, const std::string& name,
                                 const std::vector<hsize_t>& shape) {
  return open_shaped(g, name, shape).read_double();
}

std::vector<float> read_floats(const h5::Group& g, const std::string& name,
                               const std::vector<hsize_t>& shape) {
  return open_shaped(g, name, shape).read_float();
}

std::vector<std::int64_t> read_ints(const h5::Group& g, const std::string& name,
                                    const std::vector<hsize_t>& shape) {
  return open_shaped(g, name, shape).read_int();
}

void write_profile(const h5::Group& g, const Profile& profile, int compression) {
  const h5::Group p = g.create_group("profile");
  p.set_string("description", "wall time per named phase, summed over calls (and threads)");
  std::vector<std::string> names;
  std::vector<double> seconds;
  std::vector<std::int64_t> calls;
  for (const PhaseTime& ph : profile.phases()) {
    names.push_back(ph.name);
    seconds.push_back(ph.seconds);
    calls.push_back(ph.calls);
    p.set_double(ph.name, ph.seconds);
  }
  const hsize_t n = names.size();
  const h5::Dataset phase = p.write_strings("phase", names, {"none", "phase name", 0});
  phase.make_scale("phase");
  p.write("seconds", {n}, seconds, {"s", "accumulated wall time", compression})
      .attach_scale(phase, 0);
  p.write("calls", {n}, calls, {"1", "how many times the phase ran", compression})
      .attach_scale(phase, 0);
}

Profile read_profile(const h5::Group& g) {
  Profile out;
  if (!g.has_group("profile")) return out;
  const h5::Group p = g.open_group("profile");
  const std::vector<std::string> names = p.open_dataset("phase").read_strings();
  const std::vector<double> seconds = read_doubles(p, "seconds", {names.size()});
  const std::vector<std::int64_t> calls = read_ints(p, "calls", {names.size()});
  for (std::size_t i = 0; i < names.size(); ++i)
    out.add(names[i].c_str(), seconds[i], static_cast<long>(calls[i]));
  return out;
}

}  // namespace mfswarm::io
