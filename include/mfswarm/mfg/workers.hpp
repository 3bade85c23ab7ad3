#pragma once
// A fixed team of threads for the solver's loops over lines and over independent tasks. Work is
// split into the same contiguous chunks whatever runs them, and every chunk writes only its own
// outputs, so results are bit-identical for any thread count. Sums over chunks are left to the
// caller, in a fixed order. With one thread everything runs inline on the caller.
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace mfswarm {

class Workers {
 public:
  explicit Workers(int threads);
  ~Workers();
  Workers(const Workers&) = delete;
  Workers& operator=(const Workers&) = delete;

  int size() const { return threads_; }
  // Calls f(t) for t = 0 .. size() - 1, each on its own thread (t = 0 on the caller); returns when
  // all are done.
  void each(const std::function<void(int)>& f);
  // Splits [0, count) into size() contiguous chunks and calls f(begin, end, t) for chunk t.
  void range(int count, const std::function<void(int, int, int)>& f);

 private:
  void loop(int t);
  int threads_;
  std::vector<std::thread> pool_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int)>* job_ = nullptr;
  long generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
};

// w->range(count, f) when there is a team, else f(0, count, 0) inline.
inline void run_range(Workers* w, int count, const std::function<void(int, int, int)>& f) {
  if (w)
    w->range(count, f);
  else
    f(0, count, 0);
}

}  // namespace mfswarm
