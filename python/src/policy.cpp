// mfswarm._core's policies: solve() (the CLI's `solve`: the memory check, then the solve), the
// table's arrays as read-only NumPy views of its own memory, its layout (io/policy_file.hpp) for
// the xarray view, and the policy file written and read by the io layer.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <atomic>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "blocking.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/io/policy_file.hpp"
#include "mfswarm/study/memory_fit.hpp"
#include "mfswarm/study/pipeline.hpp"
#include "mfswarm/study/reliability.hpp"

namespace mfswarm::python {
namespace {

// A read-only NumPy view of `values` (row-major over `shape`), kept alive by `owner`.
py::array view(const std::vector<double>& values, const std::vector<py::ssize_t>& shape,
               const py::handle& owner) {
  std::size_t count = 1;
  for (py::ssize_t n : shape) count *= static_cast<std::size_t>(n);
  if (count != values.size())  // never for the solver's and the reader's tables
    throw std::length_error("a policy array holds " + std::to_string(values.size()) +
                            " values, its axes need " + std::to_string(count));
  std::vector<py::ssize_t> strides(shape.size(), sizeof(double));
  for (std::size_t k = shape.size(); k-- > 1;) strides[k - 1] = strides[k] * shape[k];
  py::array a(py::dtype::of<double>(), shape, strides, values.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// The points of a layout axis (a small copy: the axes are not the table's memory): float64, or
// int64 for an index axis, as the file stores them.
py::array axis_points(const io::PolicyAxis& a) {
  if (a.index) {
    py::array_t<std::int64_t> p(a.axis.size);
    for (int i = 0; i < a.axis.size; ++i) p.mutable_at(i) = i;
    return p;
  }
  py::array_t<double> p(a.axis.size);
  for (int i = 0; i < a.axis.size; ++i) p.mutable_at(i) = a.axis.at(i);
  return p;
}

py::object attribute_value(const io::Attribute& a) {
  if (const auto* i = std::get_if<std::int64_t>(&a.value)) return py::int_(*i);
  if (const auto* d = std::get_if<double>(&a.value)) return py::float_(*d);
  return py::str(std::get<std::string>(a.value));
}

// Each array of the layout with its shape over the layout's axes (every time level).
struct ShapedArray {
  const io::PolicyArray* array;
  std::vector<py::ssize_t> shape;
};
std::vector<ShapedArray> shaped(const io::PolicyLayout& l) {
  std::vector<ShapedArray> out;
  for (const io::PolicyArray& a : l.arrays) {
    ShapedArray s{&a, {}};
    for (const std::string& d : a.dims)
      for (const io::PolicyAxis& axis : l.axes)
        if (axis.name == d) s.shape.push_back(axis.axis.size);
    out.push_back(std::move(s));
  }
  return out;
}

py::dict report_of(const SolveReport& r) {
  py::dict d;
  d["status"] = to_string(r.status);
  d["iterations"] = r.iterations;
  d["residual_density"] = r.residual_density;
  d["residual_velocity"] = r.residual_velocity;
  d["initial_guess"] = r.initial_guess;
  d["seconds"] = r.seconds;
  d["control_residual"] = r.control_residual;
  d["control_iterations"] = r.control_iterations;
  d["failure"] = r.failure;
  py::dict phases;
  for (const PhaseTime& p : r.profile.phases()) phases[py::str(p.name)] = p.seconds;
  d["profile"] = phases;
  return d;
}

PolicyHandle solve(const ConfigHandle& c, const py::object& threads, const py::object& progress) {
  const Scenario& s = *c.scenario;
  const int n = thread_count(threads);
  const study::Work work{.solve_threads = n};
  study::enforce_fit(s, work, study::memory_need(s, work));  // before any work

  std::atomic<bool> stop{false};
  ProgressBox box;
  box.set({{"iteration", 0.0},
           {"max_iterations", s.mfg.max_iterations},
           {"tolerance", s.mfg.tolerance},
           {"dx", s.mfg.dx}});
  SolveOptions options;
  options.stop = &stop;
  options.progress = [&](int it, double rm, double rv) {
    box.set({{"iteration", it}, {"residual_density", rm}, {"residual_velocity", rv}});
  };
  options.on_grid = [&](double dx) { box.set({{"dx", dx}, {"iteration", 0.0}}); };
  std::string warning;
  PolicyTable table;
  run_blocking(
      [&] {
        table = study::solve_with_options(
            s, options, [&](const std::string& w) { warning = w; }, n);
      },
      stop, [&] { box.deliver(progress); });
  if (table.report.interrupted) {  // only a stop sets it, and only Ctrl-C sets stop
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  if (!warning.empty() && PyErr_WarnEx(PyExc_RuntimeWarning, warning.c_str(), 2) != 0)
    throw py::error_already_set();
  return {std::make_shared<const PolicyTable>(std::move(table)), c.scenario, kSolvedInPython};
}

PolicyHandle load_policy(const std::string& path) {
  PolicyTable table;
  {
    py::gil_scoped_release released;
    table = io::load_policy_file(path);
  }
  std::shared_ptr<const Scenario> solved;
  try {  // the scenario it was solved for, when its stored config still loads
    solved = std::make_shared<const Scenario>(
        load_scenario_string(table.config_yaml, path + " (config)"));
  } catch (const InputError&) {
  }
  return {std::make_shared<const PolicyTable>(std::move(table)), solved, path};
}

}  // namespace

void bind_policy(py::module_& m) {
  py::class_<PolicyHandle>(m, "Policy")
      .def_readonly("source", &PolicyHandle::source)
      .def_property_readonly("dims", [](const PolicyHandle& p) { return p.table->dims; })
      .def_property_readonly("config",
                             [](const PolicyHandle& p) -> py::object {
                               if (!p.scenario) return py::none();
                               return py::cast(ConfigHandle{p.scenario, p.source});
                             })
      .def_property_readonly("report",
                             [](const PolicyHandle& p) { return report_of(p.table->report); })
      .def_property_readonly("config_yaml",
                             [](const PolicyHandle& p) { return p.table->config_yaml; })
      .def_property_readonly("rate_best", [](const PolicyHandle& p) { return p.table->rate_best; })
      .def_property_readonly("energy_floor",
                             [](const PolicyHandle& p) { return p.table->energy_floor; })
      // The mean-field prediction of a reliability metric on the run's sample times, as `tune`
      // judges it (study/reliability.hpp).
      .def(
          "mf_metric",
          [](const PolicyHandle& p, const std::string& metric, double threshold) {
            if (!p.scenario)
              throw InputError("policy",
                               "'" + p.source + "' has no config that loads; its metric needs one");
            const study::MetricSpec m{study::parse_metric("metric", metric), threshold};
            return study::mf_metric(*p.table, *p.scenario, m);
          },
          py::arg("metric") = "time_avg_collision_fraction", py::arg("threshold") = 0.2)
      .def_property_readonly("resident_bytes",
                             [](const PolicyHandle& p) { return resident_bytes(*p.table); })
      // The array `name` of the layout as a read-only view of the table, or None when the table
      // does not hold it.
      .def("array",
           [](const py::object& self, const std::string& name) -> py::object {
             const PolicyHandle& p = self.cast<const PolicyHandle&>();
             const io::PolicyLayout l = io::policy_layout(*p.table);
             for (const ShapedArray& a : shaped(l))
               if (a.array->name == name)
                 return a.array->values->empty() ? py::object(py::none())
                                                 : view(*a.array->values, a.shape, self);
             throw py::key_error("a policy has no array '" + name + "'");
           })
      // The layout on every time level: attributes, axes (name, points, attributes) and arrays
      // (name, dimensions, view or None, attributes).
      .def("layout",
           [](const py::object& self) {
             const PolicyHandle& p = self.cast<const PolicyHandle&>();
             const io::PolicyLayout l = io::policy_layout(*p.table);
             py::dict attributes;
             for (const io::Attribute& a : l.attributes)
               attributes[py::str(a.name)] = attribute_value(a);
             py::list axes, arrays;
             for (const io::PolicyAxis& a : l.axes) {
               py::dict at;
               at["units"] = a.units;
               at["description"] = a.description;
               if (!a.index) {
                 at["origin"] = a.axis.origin;
                 at["step"] = a.axis.step;
               }
               axes.append(py::make_tuple(a.name, axis_points(a), a.index, at));
             }
             for (const ShapedArray& a : shaped(l)) {
               py::dict at;
               at["units"] = a.array->units;
               at["description"] = a.array->description;
               py::object data = a.array->values->empty() ? py::object(py::none())
                                                          : view(*a.array->values, a.shape, self);
               arrays.append(py::make_tuple(a.array->name, a.array->dims, data, at));
             }
             py::dict d;
             d["attributes"] = attributes;
             d["axes"] = axes;
             d["arrays"] = arrays;
             return d;
           })
      .def(
          "save",
          [](const PolicyHandle& p, const std::string& path, const py::object& compression) {
            const int level = compression.is_none()
                                  ? (p.scenario ? p.scenario->output.compression : 0)
                                  : compression.cast<int>();
            if (level < 0 || level > 9)
              throw InputError("compression", "is " + std::to_string(level) + "; give 0 to 9");
            py::gil_scoped_release released;
            io::save_policy_file(path, *p.table, {"", python_command("Policy.save")}, level);
          },
          py::arg("path"), py::arg("compression") = py::none());
  m.def("array_names", [] {
    std::vector<std::string> names;
    for (const io::PolicyArray& a : io::policy_layout(PolicyTable{}).arrays)
      names.push_back(a.name);
    return names;
  });
  m.def("solve", &solve, py::arg("config"), py::arg("threads") = py::none(),
        py::arg("progress") = py::none());
  m.def("load_policy", &load_policy, py::arg("path"));
}

}  // namespace mfswarm::python
