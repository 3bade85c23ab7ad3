// mfswarm._core's configs: loading through the one YAML loader (a file, YAML text made from a
// Python dict, the defaults) with `--set`-style overrides, the canonical dump, and the scenario as
// a Python dict. Every key goes through the field table, so new keys need no change here.
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "mfswarm/config/fields.hpp"
#include "mfswarm/config/load.hpp"

namespace mfswarm::python {
namespace {

ConfigHandle handle(Scenario s, std::string source) {
  return {std::make_shared<const Scenario>(std::move(s)), std::move(source)};
}

// A field's value as Python gives it: float, int, bool, or the enumerator's YAML name.
py::object field_value(const Field& f, double v) {
  switch (f.type) {
    case FieldType::real:
      return py::float_(v);
    case FieldType::integer:
    case FieldType::uint32:
      return py::int_(static_cast<long long>(v));
    case FieldType::boolean:
      return py::bool_(v != 0.0);
    case FieldType::enumeration:
      return py::str(std::string(f.names[static_cast<std::size_t>(v)]));
  }
  return py::none();
}

// A scalar of the dump outside the field table (a hotspot's keys, a map's file): an int, a float,
// a bool or the text, as YAML's core schema reads it.
py::object scalar_value(const std::string& text) {
  long long i = 0;
  const char* end = text.data() + text.size();
  if (auto r = std::from_chars(text.data(), end, i);
      r.ec == std::errc() && r.ptr == end && !text.empty())
    return py::int_(i);
  double d = 0.0;
  if (auto r = std::from_chars(text.data(), end, d);
      r.ec == std::errc() && r.ptr == end && !text.empty())
    return py::float_(d);
  if (text == "true") return py::bool_(true);
  if (text == "false") return py::bool_(false);
  return py::str(text);
}

// The dump's node at `path` ("section.name", "users.hotspots") as Python values.
py::object to_python(const YAML::Node& n, const std::string& path, const Scenario& s) {
  if (n.IsMap()) {
    py::dict d;
    for (const auto& item : n) {
      const std::string key = item.first.Scalar();
      d[py::str(key)] = to_python(item.second, path.empty() ? key : path + "." + key, s);
    }
    return d;
  }
  if (n.IsSequence()) {
    py::list l;
    for (const auto& item : n) l.append(to_python(item, path + "[]", s));
    return l;
  }
  if (n.IsScalar()) {
    if (const Field* f = find_field(path)) return field_value(*f, f->get(s));
    return scalar_value(n.Scalar());
  }
  return py::none();
}

}  // namespace

void bind_config(py::module_& m) {
  py::class_<ConfigHandle>(m, "Config")
      .def_readonly("source", &ConfigHandle::source)
      .def("dump", [](const ConfigHandle& c) { return dump_yaml(*c.scenario); })
      .def("to_dict",
           [](const ConfigHandle& c) {
             return to_python(YAML::Load(dump_yaml(*c.scenario)), "", *c.scenario);
           })
      .def("with_overrides",
           [](const ConfigHandle& c, const std::vector<std::string>& sets) {
             return handle(apply_overrides(*c.scenario, sets), c.source);
           })
      .def("differing_keys", [](const ConfigHandle& a, const ConfigHandle& b) {
        return differing_keys(*a.scenario, *b.scenario);
      });
  m.def("load_config_file", [](const std::string& path, const std::vector<std::string>& sets) {
    return handle(load_scenario_file(path, sets), path);
  });
  m.def("load_config_text", [](const std::string& yaml, const std::string& source,
                               const std::vector<std::string>& sets) {
    return handle(load_scenario_string(yaml, source, sets), source);
  });
  m.def("default_config", [](const std::vector<std::string>& sets) {
    return handle(apply_overrides(paper_defaults(), sets), "");
  });
  m.def("field_keys", [] {
    std::vector<std::string> keys;
    for (const Field& f : scenario_fields()) keys.emplace_back(f.key);
    return keys;
  });
  m.def("config_reference", [] { return config_reference(); });
}

}  // namespace mfswarm::python
