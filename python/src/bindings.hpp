#pragma once
// What the files of the extension module mfswarm._core share: the objects the Python package
// wraps (each immutable once made) and each file's part of the module. The Python package
// (python/mfswarm/) gives them their public names; docs/python.md describes the API.
#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "mfswarm/config/scenario.hpp"
#include "mfswarm/policy/policy_table.hpp"
#include "mfswarm/sim/run_result.hpp"

namespace mfswarm::python {
namespace py = pybind11;

// A validated scenario and where it came from: a config file, "<dict>" (a Python dict), or
// empty for the paper's defaults (as `mfswarm` without --config).
struct ConfigHandle {
  std::shared_ptr<const Scenario> scenario;
  std::string source;
};

// A solved or loaded policy table, the scenario it was solved for (null when a file's stored
// config no longer loads), and what messages call it (a file name, or kSolvedInPython).
struct PolicyHandle {
  std::shared_ptr<const PolicyTable> table;
  std::shared_ptr<const Scenario> scenario;
  std::string source;
};
inline constexpr const char* kSolvedInPython = "<solved in Python>";

// What shows a policy's config in a message: its Policy.config (and for a file, mfswarm info).
std::string shown_by(const PolicyHandle& p);

// A finished Monte Carlo run, the scenario it flew and the warning of its policy's fit.
struct RunHandle {
  std::shared_ptr<const RunResult> run;
  std::shared_ptr<const Scenario> scenario;
  std::string config_source;  // the ConfigHandle's source
  std::string warning;
};

// Worker threads from a Python argument: None or 0 is every core, as the CLI's --threads 0.
// InputError on "threads" outside 0..1024.
int thread_count(const py::object& threads);

// The command attribute of the files the module writes, e.g. "mfswarm.solve (Python)".
std::string python_command(const std::string& function);

void bind_errors(py::module_& m);   // errors.cpp
void bind_config(py::module_& m);   // config.cpp
void bind_policy(py::module_& m);   // policy.cpp
void bind_run(py::module_& m);      // run.cpp
void bind_channel(py::module_& m);  // channel.cpp
void bind_studies(py::module_& m);  // studies.cpp

}  // namespace mfswarm::python
