// Long work off the GIL, with Ctrl-C and progress (blocking.hpp).
#include "blocking.hpp"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <optional>
#include <thread>

namespace mfswarm::python {

void run_blocking(const std::function<void()>& work, std::atomic<bool>& stop,
                  const std::function<void()>& tick) {
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  std::exception_ptr failure;
  std::optional<py::error_already_set> python_error;  // Ctrl-C, or a failing progress callback
  auto take_python_error = [&](py::error_already_set& e) {
    if (!python_error) python_error.emplace(std::move(e));
    stop = true;
  };
  {
    py::gil_scoped_release released;
    std::thread worker([&] {
      try {
        work();
      } catch (...) {
        failure = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(m);
      done = true;
      cv.notify_all();
    });
    const auto poll = std::chrono::duration<double>(kPollSeconds);
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(m);
        if (cv.wait_for(lock, poll, [&] { return done; })) break;
      }
      py::gil_scoped_acquire held;
      if (!python_error && PyErr_CheckSignals() != 0) {
        py::error_already_set e;  // takes the pending exception (KeyboardInterrupt)
        take_python_error(e);
      }
      if (tick && !python_error) {
        try {
          tick();
        } catch (py::error_already_set& e) {
          take_python_error(e);
        }
      }
    }
    worker.join();
  }
  if (python_error) throw std::move(*python_error);
  if (failure) std::rethrow_exception(failure);
  if (tick) tick();
}

void ProgressBox::set(std::initializer_list<std::pair<const char*, double>> values) {
  const std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [name, value] : values) values_[name] = value;
  ++version_;
}

void ProgressBox::deliver(const py::object& callback) {
  if (callback.is_none()) return;
  py::dict d;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (version_ == delivered_) return;
    delivered_ = version_;
    for (const auto& [name, value] : values_) d[py::str(name)] = value;
  }
  callback(d);
}

}  // namespace mfswarm::python
