#pragma once
// A fixed team of threads that runs one job on every member and returns when all are done: the
// hand-over under the solver's loops over lines (mfg/workers.hpp) and the simulator's slabs
// (sim/slab_pool.hpp). A hand-over costs two wake-ups, and the solver makes about twenty per time
// level, so a member that has finished waits by spinning for a short while (kSpin) before it
// sleeps on a condition variable. Spinning is bounded so that a team sharing its cores with other
// processes gives them back within that time. Every member runs a job in the caller's
// floating-point mode.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace mfswarm {

class ThreadTeam {
 public:
  // How long an idle member spins before it sleeps.
  static constexpr std::chrono::microseconds kSpin{200};

  // `threads` counts the caller: ThreadTeam(2) starts one thread, ThreadTeam(1) none.
  explicit ThreadTeam(int threads);
  ~ThreadTeam();
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;

  int size() const { return threads_; }
  // Calls f(t) for t = 0 .. size() - 1, each on its own member (t = 0 on the caller); returns
  // when all are done. Not reentrant.
  void each(const std::function<void(int)>& f);

 private:
  void loop(int t);

  int threads_;
  std::vector<std::thread> pool_;
  const std::function<void(int)>* job_ = nullptr;  // published by generation_
  unsigned fp_mode_ = 0;                           // the caller's MXCSR, published likewise
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> pending_{0};             // members still on the current job
  std::atomic<int> sleepers_{0};            // members asleep on wake_
  std::atomic<bool> caller_asleep_{false};  // the caller asleep on done_
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable wake_, done_;
};

// True when pred(x) holds for every x of [p, p + n): the scan of a large field split over a
// team of `threads` (the caller included), serial below a million values.
template <class T, class Pred>
bool parallel_all_of(const T* p, std::size_t n, int threads, Pred pred) {
  auto all = [&](std::size_t i0, std::size_t i1) {
    for (std::size_t i = i0; i < i1; ++i)
      if (!pred(p[i])) return false;
    return true;
  };
  if (threads <= 1 || n < (std::size_t{1} << 20)) return all(0, n);
  ThreadTeam team(threads);
  std::vector<char> ok(static_cast<std::size_t>(threads));
  const std::size_t k = static_cast<std::size_t>(threads);
  team.each([&](int t) {
    const std::size_t u = static_cast<std::size_t>(t);
    ok[u] = all(n * u / k, n * (u + 1) / k);
  });
  for (char c : ok)
    if (!c) return false;
  return true;
}

}  // namespace mfswarm
