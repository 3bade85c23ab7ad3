// mfswarm._core's studies, each the CLI command's flow over the same study functions, returning
// the bytes of the file the command writes (an in-memory image) for the xarray view:
//   nash   (`mfswarm nash`): the checks, the memory check, the solve when no policy is given,
//          the ε-Nash gap;
//   ceiling (`mfswarm ceiling`): the ceiling map of a sweep's cells;
//   tune   (`mfswarm tune`): the checks, the memory check, the search, the verifying flight.
#include <pybind11/stl.h>

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "blocking.hpp"
#include "mfswarm/config/load.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/io/atomic.hpp"
#include "mfswarm/io/ceiling_file.hpp"
#include "mfswarm/io/nash_file.hpp"
#include "mfswarm/io/policy_match.hpp"
#include "mfswarm/sim/simulate.hpp"
#include "mfswarm/study/ceiling_map.hpp"
#include "mfswarm/study/ceiling_table.hpp"
#include "mfswarm/study/memory_fit.hpp"
#include "mfswarm/study/nash_request.hpp"
#include "mfswarm/study/nash_table.hpp"
#include "mfswarm/study/pipeline.hpp"
#include "mfswarm/study/policy_fit.hpp"
#include "mfswarm/study/sweep_axes.hpp"
#include "mfswarm/study/tune.hpp"

namespace mfswarm::python {
namespace {

// Emits the warnings a study collected as Python RuntimeWarnings.
void warn_all(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings)
    if (PyErr_WarnEx(PyExc_RuntimeWarning, w.c_str(), 2) != 0) throw py::error_already_set();
}

py::bytes nash(const ConfigHandle& c, const std::vector<double>& size_values,
               const std::optional<PolicyHandle>& policy,
               const std::optional<PolicyHandle>& deviation, int replications, long long uav_runs,
               int deviators, const py::object& threads, const py::object& progress,
               const std::string& output) {
  if (!output.empty()) io::check_writable(output, "output");  // before any work
  const Scenario& s = *c.scenario;
  study::NashOptions o;
  o.sizes = study::nash_sizes(size_values, "sizes");
  o.replications = replications;
  o.uav_runs = uav_runs;
  o.deviators = deviators;
  o.threads = thread_count(threads);
  study::check_nash_request(s, o, c.source);
  std::string fit;
  if (policy)
    fit = study::check_policy_fits(*policy->table, s, policy->source, c.source, shown_by(*policy));
  const study::NashMemory need =
      study::nash_memory(s, o.sizes, o.threads, policy ? resident_bytes(*policy->table) : 0.0);
  study::enforce_fit(need.largest, need.work, study::memory_need(need.largest, need.work));
  if (deviation) {
    io::check_policy_dims(deviation->table->dims, s.geometry.dims, deviation->source,
                          c.source.empty() ? "defaults" : c.source);
    o.deviation = deviation->table.get();
  }

  std::atomic<bool> stop{false};
  o.stop = &stop;
  ProgressBox box;
  o.progress = [&](int size, int done, int total) {
    box.set({{"size", o.sizes[static_cast<std::size_t>(size)]},
             {"size_index", size},
             {"sizes", static_cast<double>(o.sizes.size())},
             {"done", done},
             {"total", total}});
  };
  std::vector<std::string> warnings;
  if (!fit.empty()) warnings.push_back(fit);
  study::NashResult result;
  PolicyTable solved;
  run_blocking(
      [&] {
        const PolicyTable* table = policy ? policy->table.get() : nullptr;
        if (!table) {  // as `mfswarm nash` without --policy: solve the scenario first
          SolveOptions so;
          so.stop = &stop;
          solved = study::solve_with_options(
              s, so, [&](const std::string& w) { warnings.push_back(w); }, o.threads);
          if (solved.report.interrupted) return;
          table = &solved;
        }
        study::nash_gap(s, *table, o, result);
      },
      stop, [&] { box.deliver(progress); });
  warn_all(warnings);
  const io::NashTable table = study::nash_table(result);
  const io::Provenance prov{dump_yaml(s), python_command("nash"), fit};
  std::string bytes;
  {
    py::gil_scoped_release released;
    if (!output.empty()) io::save_nash_file(output, table, prov);
    bytes = io::file_image("nash", [&](h5::File& f) { io::write_nash_file(f, table, prov); });
  }
  return py::bytes(bytes);
}

py::bytes ceiling(const std::optional<ConfigHandle>& c, const std::string& path,
                  const std::vector<std::string>& sets, const study::SweepAxes& axes,
                  const std::string& output) {
  if (!output.empty()) io::check_writable(output, "output");
  Scenario base;
  study::SweepSpec spec;
  if (c)
    base = *c->scenario;
  else
    study::load_sweep_base(path, sets, base, spec);
  study::apply_sweep_axes(axes, spec, false);
  std::string bytes;
  {
    py::gil_scoped_release released;
    const io::CeilingTable table = study::ceiling_table(spec, study::ceiling_map(spec, base));
    const io::SweepIdentity id{dump_yaml(base), spec.yaml(), spec.sweep_key()};
    const io::Provenance prov{"", python_command("ceiling")};
    if (!output.empty()) io::write_ceiling_file(output, id, prov, table);
    bytes = io::file_image("ceiling", [&](h5::File& f) { io::write_ceiling(f, id, prov, table); });
  }
  return py::bytes(bytes);
}

py::bytes tune(const ConfigHandle& c, const std::string& key, double lo, double hi,
               const std::string& metric, double target, double threshold, double tolerance,
               int max_evaluations, const py::object& threads, const py::object& progress,
               const std::string& output) {
  if (!output.empty()) io::check_writable(output, "output");
  const Scenario& base = *c.scenario;
  study::TuneRequest r;
  r.key = key;
  r.lo = lo;
  r.hi = hi;
  r.metric.metric = study::parse_metric("metric", metric);
  r.metric.threshold = threshold;
  r.target = target;
  r.tolerance = tolerance;
  r.max_evaluations = max_evaluations;
  if (max_evaluations < 2 || max_evaluations > 1000)
    throw InputError("max_evaluations",
                     "is " + std::to_string(max_evaluations) + "; give 2 to 1000");
  if (!(threshold >= 0.0 && threshold <= 1.0)) throw InputError("threshold", "must lie in [0, 1]");
  study::check_tune_request(base, r);
  const int n = thread_count(threads);
  // The search solves on one thread and keeps every evaluation's velocity.
  const study::Work work{.simulate = true, .sim_threads = n, .searches = r.max_evaluations};
  study::enforce_fit(base, work, study::memory_need(base, work));

  std::atomic<bool> stop{false};
  ProgressBox box;
  std::vector<std::string> warnings;
  study::TuneOutcome t;
  RunResult run;
  int evaluations = 0;
  run_blocking(
      [&] {
        try {
          t = study::tune(
              base, r, [&](const std::string& w) { warnings.push_back(w); },
              [&](const study::TuneStep& step) {
                box.set({{"evaluations", ++evaluations},
                         {"max_evaluations", r.max_evaluations},
                         {"value", step.value},
                         {"metric", step.metric}});
              },
              &stop);
        } catch (const study::Stopped&) {
          return;  // run_blocking raises the KeyboardInterrupt that set `stop`
        }
        if (t.status != TargetStatus::found) return;
        SimOptions so;  // the verifying flight
        so.threads = n;
        so.stop = &stop;
        run = simulate(t.scenario, &t.policy, so);
      },
      stop, [&] { box.deliver(progress); });
  warn_all(warnings);
  if (t.status != TargetStatus::found) {
    const py::object cls = py::module_::import("mfswarm.errors").attr("TargetUnreachable");
    PyErr_SetObject(cls.ptr(), cls(study::describe_miss(r, t) + "; nothing was written").ptr());
    throw py::error_already_set();
  }
  const study::TuneVerification v = study::verify_tune(r, t, run);
  std::string bytes;
  {
    py::gil_scoped_release released;
    const auto writer = [&](h5::File& f) {
      study::write_tune_file(f, r, t, run, v, python_command("tune"));
    };
    if (!output.empty()) io::write_file_atomically(output, writer);
    bytes = io::file_image("tune", writer);
  }
  return py::bytes(bytes);
}

}  // namespace

void bind_studies(py::module_& m) {
  m.def("nash", &nash, py::arg("config"), py::arg("sizes"), py::arg("policy") = py::none(),
        py::arg("deviation") = py::none(), py::arg("replications") = 0, py::arg("uav_runs") = 0,
        py::arg("deviators") = 0, py::arg("threads") = py::none(), py::arg("progress") = py::none(),
        py::arg("output") = "");
  m.def(
      "ceiling",
      [](const std::optional<ConfigHandle>& c, const std::string& path,
         const std::vector<std::string>& sets, const std::vector<std::string>& keys,
         const std::vector<std::string>& values, const std::vector<std::string>& variants,
         const std::string& output) {
        return ceiling(c, path, sets, {keys, values, variants}, output);
      },
      py::arg("config"), py::arg("path"), py::arg("sets"), py::arg("keys"), py::arg("values"),
      py::arg("variants"), py::arg("output") = "");
  m.def("tune", &tune, py::arg("config"), py::arg("key"), py::arg("lo"), py::arg("hi"),
        py::arg("metric"), py::arg("target"), py::arg("threshold") = 0.2,
        py::arg("tolerance") = 1e-4, py::arg("max_evaluations") = 40,
        py::arg("threads") = py::none(), py::arg("progress") = py::none(), py::arg("output") = "");
  m.def("file_kind", [](const std::string& path) {
    py::gil_scoped_release released;
    return io::read_kind(h5::File::open_read(path));
  });
}

}  // namespace mfswarm::python
