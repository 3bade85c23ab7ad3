#pragma once
// Long work (a solve, a flight) called from Python: the GIL is released for its whole length,
// Ctrl-C raises KeyboardInterrupt within a fraction of a second, and its progress is drawn from
// the calling thread.
#include <pybind11/pybind11.h>

#include <atomic>
#include <functional>
#include <initializer_list>
#include <map>
#include <mutex>
#include <string>
#include <utility>

namespace mfswarm::python {
namespace py = pybind11;

// How often the waiting thread looks at Python's signals and the progress [s].
inline constexpr double kPollSeconds = 0.05;

// Runs `work` on a thread of its own while the calling thread, without the GIL, waits. Every
// kPollSeconds it takes the GIL back to run Python's signal handlers (they run on the main thread
// only: Ctrl-C raises KeyboardInterrupt there) and then `tick`. A Python exception from either
// sets `stop`, waits for `work` to return, and is raised; an exception of `work` is rethrown.
// `tick` runs once more after `work` has returned.
void run_blocking(const std::function<void()>& work, std::atomic<bool>& stop,
                  const std::function<void()>& tick = {});

// The latest progress numbers of a running work, set from any of its threads and handed to a
// Python callable as a dict from the waiting thread.
class ProgressBox {
 public:
  void set(std::initializer_list<std::pair<const char*, double>> values);
  // Calls `callback(dict)` (not None) when the numbers changed since its last call. GIL held.
  void deliver(const py::object& callback);

 private:
  std::mutex mutex_;
  std::map<std::string, double> values_;
  long version_ = 0, delivered_ = 0;
};

}  // namespace mfswarm::python
