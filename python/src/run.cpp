// mfswarm._core's runs: simulate() (the CLI's `simulate`: the policy's presence and fit, the
// memory check, then the flight), the run's summaries and counters, and the run file written by
// the io layer, to a path or as an in-memory image for the xarray view.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <atomic>
#include <memory>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "blocking.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/io/atomic.hpp"
#include "mfswarm/io/run_file.hpp"
#include "mfswarm/sim/simulate.hpp"
#include "mfswarm/study/memory_fit.hpp"
#include "mfswarm/study/policy_fit.hpp"

namespace mfswarm::python {
namespace {

io::Provenance provenance(const RunHandle& r) {
  return {dump_yaml(*r.scenario), python_command("simulate"), r.warning};
}

io::StorageOptions storage(const Scenario& s) {
  return {s.output.compression, s.output.per_replication};
}

py::dict summaries(const RunResult& run) {
  py::dict d;
  for (const Summary& s : run.summaries) {
    py::dict e;
    e["mean"] = s.mean;
    e["ci95"] = s.ci95;
    e["defined"] = s.defined;
    e["replications"] = run.replications;
    e["units"] = s.units;
    e["description"] = s.description;
    d[py::str(s.name)] = e;
  }
  return d;
}

py::dict counters(const RunResult& run) {
  py::dict d;
  for (const Counter& c : run.counters) {
    long long total = 0;
    for (std::int64_t n : c.per_replication) total += n;
    d[py::str(c.name)] = total;
  }
  return d;
}

RunHandle simulate(const ConfigHandle& c, const std::optional<PolicyHandle>& policy,
                   const py::object& threads, const py::object& progress) {
  // Every input is checked before any work: the policy's presence and fit, then the memory.
  const Scenario& s = *c.scenario;
  study::require_policy(s, policy.has_value(), "policy");
  RunHandle r{nullptr, c.scenario, c.source, ""};
  if (policy)
    r.warning =
        study::check_policy_fits(*policy->table, s, policy->source, c.source, shown_by(*policy));
  const int n = thread_count(threads);
  const double policy_bytes = policy ? resident_bytes(*policy->table) : 0.0;
  const study::Work work{
      .solve = false, .simulate = true, .sim_threads = n, .policy_bytes = policy_bytes};
  study::enforce_fit(s, work, study::memory_need(s, work));
  if (!r.warning.empty() && PyErr_WarnEx(PyExc_UserWarning, r.warning.c_str(), 2) != 0)
    throw py::error_already_set();

  std::atomic<bool> stop{false};
  ProgressBox box;
  SimOptions so;
  so.threads = n;
  so.stop = &stop;
  so.progress = [&](const SimProgress& p) {
    box.set({{"replications_done", p.replications_done},
             {"replications_total", p.replications_total},
             {"steps_done", static_cast<double>(p.steps_done)},
             {"steps_total", static_cast<double>(p.steps_total)},
             {"num_uavs", p.num_uavs},
             {"time", p.time},
             {"horizon", p.horizon}});
  };
  RunResult run;
  run_blocking([&] { run = mfswarm::simulate(s, policy ? policy->table.get() : nullptr, so); },
               stop, [&] { box.deliver(progress); });
  r.run = std::make_shared<const RunResult>(std::move(run));
  return r;
}

}  // namespace

void bind_run(py::module_& m) {
  py::class_<RunHandle>(m, "Run")
      .def_readonly("warning", &RunHandle::warning)
      .def_property_readonly("config",
                             [](const RunHandle& r) {
                               return ConfigHandle{r.scenario, r.config_source};
                             })
      .def_property_readonly("summary", [](const RunHandle& r) { return summaries(*r.run); })
      .def_property_readonly("counters", [](const RunHandle& r) { return counters(*r.run); })
      .def_property_readonly("replications", [](const RunHandle& r) { return r.run->replications; })
      .def_property_readonly("num_uavs", [](const RunHandle& r) { return r.run->num_uavs; })
      .def_property_readonly("dims", [](const RunHandle& r) { return r.run->dims; })
      .def_property_readonly("seed", [](const RunHandle& r) { return r.run->seed; })
      .def_property_readonly("seconds", [](const RunHandle& r) { return r.run->seconds; })
      .def_property_readonly("collision_engine",
                             [](const RunHandle& r) { return r.run->collision_engine; })
      // The run file's bytes (write_run_file), built in memory.
      .def("image",
           [](const RunHandle& r) {
             std::string bytes;
             {
               py::gil_scoped_release released;
               bytes = io::file_image("run", [&](h5::File& f) {
                 io::write_run_file(f, *r.run, provenance(r), nullptr, storage(*r.scenario));
               });
             }
             return py::bytes(bytes);
           })
      .def("save", [](const RunHandle& r, const std::string& path) {
        py::gil_scoped_release released;
        io::save_run_file(path, *r.run, provenance(r), nullptr, storage(*r.scenario));
      });
  m.def("simulate", &simulate, py::arg("config"), py::arg("policy") = py::none(),
        py::arg("threads") = py::none(), py::arg("progress") = py::none());
}

}  // namespace mfswarm::python
