#include "mfswarm/core/thread_team.hpp"

#include <algorithm>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace mfswarm {
namespace {

// The caller's floating-point mode (MXCSR: flush-to-zero, denormals-are-zero, rounding) is a
// per-thread register; the members take it over for each job, so a job computes the same bits on
// whichever member runs it (a step that flushes subnormals flushes them on every member).
unsigned fp_mode() {
#if defined(__x86_64__) || defined(__i386__)
  return _mm_getcsr();
#else
  return 0;
#endif
}

void set_fp_mode([[maybe_unused]] unsigned mode) {
#if defined(__x86_64__) || defined(__i386__)
  _mm_setcsr(mode);
#endif
}

void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#endif
}

// Spins until ready() or ThreadTeam::kSpin has passed; true when ready.
template <class Ready>
bool spin_for(Ready&& ready) {
  const auto until = std::chrono::steady_clock::now() + ThreadTeam::kSpin;
  for (unsigned i = 1;; ++i) {
    if (ready()) return true;
    cpu_relax();
    if (i % 64 == 0 && std::chrono::steady_clock::now() > until) return ready();
  }
}

}  // namespace

ThreadTeam::ThreadTeam(int threads) : threads_(std::max(1, threads)) {
  for (int t = 1; t < threads_; ++t) pool_.emplace_back([this, t] { loop(t); });
}

ThreadTeam::~ThreadTeam() {
  stop_.store(true);
  generation_.fetch_add(1);
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    wake_.notify_all();
  }
  for (std::thread& th : pool_) th.join();
}

// The sleeping hand-shakes rely on the sequentially consistent order of the atomics: a member
// announces itself in sleepers_ before it checks for a new generation under the lock, and the
// caller publishes the generation before it reads sleepers_; so either the member sees the job or
// the caller sees the sleeper and notifies it under the lock. The same holds for pending_ and
// caller_asleep_ the other way round.
void ThreadTeam::loop(int t) {
  std::uint64_t seen = 0;
  for (;;) {
    const auto fresh = [&] { return generation_.load() != seen; };
    if (!spin_for(fresh)) {
      std::unique_lock<std::mutex> lock(mutex_);
      sleepers_.fetch_add(1);
      wake_.wait(lock, fresh);
      sleepers_.fetch_sub(1);
    }
    seen = generation_.load();
    if (stop_.load()) return;
    set_fp_mode(fp_mode_);
    (*job_)(t);
    if (pending_.fetch_sub(1) == 1 && caller_asleep_.load()) {
      const std::lock_guard<std::mutex> lock(mutex_);
      done_.notify_one();
    }
  }
}

void ThreadTeam::each(const std::function<void(int)>& f) {
  if (threads_ == 1) {
    f(0);
    return;
  }
  job_ = &f;
  fp_mode_ = fp_mode();
  pending_.store(threads_ - 1);
  generation_.fetch_add(1);
  if (sleepers_.load() > 0) {
    const std::lock_guard<std::mutex> lock(mutex_);
    wake_.notify_all();
  }
  f(0);
  const auto finished = [&] { return pending_.load() == 0; };
  if (!spin_for(finished)) {
    std::unique_lock<std::mutex> lock(mutex_);
    caller_asleep_.store(true);
    done_.wait(lock, finished);
    caller_asleep_.store(false);
  }
}

}  // namespace mfswarm
