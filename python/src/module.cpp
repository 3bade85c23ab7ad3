// The extension module mfswarm._core: the library's functions for the Python package.
#include <thread>

#include "bindings.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/core/version.hpp"
#include "mfswarm/io/h5.hpp"

namespace mfswarm::python {

int thread_count(const py::object& threads) {
  const int n = threads.is_none() ? 0 : threads.cast<int>();
  if (n < 0 || n > 1024)
    throw InputError("threads", "is " + std::to_string(n) + "; give 0 (every core) to 1024");
  if (n > 0) return n;
  const unsigned cores = std::thread::hardware_concurrency();
  return cores == 0 ? 1 : static_cast<int>(cores);
}

std::string shown_by(const PolicyHandle& p) {
  return p.source == kSolvedInPython ? "its Policy.config"
                                     : "its Policy.config, or mfswarm info " + p.source;
}

std::string python_command(const std::string& function) {
  return "mfswarm." + function + " (Python)";
}

}  // namespace mfswarm::python

PYBIND11_MODULE(_core, m) {
  using namespace mfswarm::python;
  m.doc() = "mfswarm's C++ library; use the package mfswarm (docs/python.md)";
  m.attr("__version__") = mfswarm::kVersion;
  // The files' chunks are compressed on every core, as the CLI's default --threads 0 does; the
  // bytes do not depend on it.
  mfswarm::h5::set_compression_threads(thread_count(py::none()));
  bind_errors(m);
  bind_config(m);
  bind_policy(m);
  bind_run(m);
  bind_channel(m);
  bind_studies(m);
}
