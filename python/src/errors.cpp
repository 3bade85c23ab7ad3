// The C++ exceptions as the Python exceptions of mfswarm.errors, each with the CLI's message:
// bad input (InputError) is ConfigError, a file that cannot be opened (FileError) FileError (a
// ConfigError and an OSError), a memory refusal MemoryLimitError, a write failure OSError, a
// divergence SolverDiverged, a failed allocation MemoryError.
#include <new>

#include "bindings.hpp"
#include "mfswarm/core/error.hpp"
#include "mfswarm/core/memory.hpp"
#include "mfswarm/io/h5.hpp"
#include "mfswarm/study/pipeline.hpp"

namespace mfswarm::python {
namespace {

// Raises errors.<name>(*args) as the pending Python exception.
void raise(const char* name, const py::tuple& args) {
  const py::object cls = py::module_::import("mfswarm.errors").attr(name);
  PyErr_SetObject(cls.ptr(), cls(*args).ptr());
}

py::list problems_of(const InputError& e) {
  py::list problems;
  for (const Problem& p : e.problems())
    problems.append(
        py::make_tuple(p.key, p.message, p.where.file, p.where.line, p.where.column, p.str()));
  return problems;
}

void raise_input_error(const InputError& e) {
  bool memory = !e.problems().empty();
  for (const Problem& p : e.problems()) memory = memory && p.key == "memory";
  // The memory check refuses with key "memory" (study/memory_fit.hpp): MemoryLimitError.
  raise(memory ? "MemoryLimitError" : "ConfigError", py::make_tuple(problems_of(e)));
}

}  // namespace

void bind_errors(py::module_&) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const FileError& e) {
      raise("FileError", py::make_tuple(problems_of(e), e.error_number()));
    } catch (const InputError& e) {
      raise_input_error(e);
    } catch (const h5::WriteError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const study::SolverDiverged& e) {
      raise("SolverDiverged", py::make_tuple(std::string(e.what())));
    } catch (const std::bad_alloc&) {
      PyErr_SetString(PyExc_MemoryError, out_of_memory_message().c_str());
    }
  });
}

}  // namespace mfswarm::python
