#pragma once
// Both cores for one replication: a small pool of threads that runs the tasks of one phase (slabs
// of UAVs) and returns when all are done. The slabs are fixed by the swarm's size, never by the
// thread count, and every reduction over slabs is combined in slab order, so a replication's data
// is bit-identical for any number of threads.
#include <algorithm>
#include <atomic>
#include <functional>

#include "mfswarm/core/thread_team.hpp"

namespace mfswarm {

// UAVs per slab: large enough that waking a thread pays off (a slab's phase work is ~50-500 us),
// even so that the Box–Muller pairs of UAVs (2m, 2m + 1) never straddle two slabs [-].
inline constexpr int kSlabUavs = 8192;
static_assert(kSlabUavs % 2 == 0);

inline int slab_count(int n) { return n <= 0 ? 0 : (n + kSlabUavs - 1) / kSlabUavs; }

class SlabPool {
 public:
  // `threads` counts the caller: SlabPool(2) starts one helper thread; SlabPool(1) starts none.
  explicit SlabPool(int threads) : team_(threads) {}

  int threads() const { return team_.size(); }

  // Calls task(k) for k in [0, tasks), spread over the pool (each member takes the next task
  // until none is left); the caller works too. Not reentrant.
  void run(int tasks, const std::function<void(int)>& task) {
    // The job captures one reference, which std::function holds without allocating.
    struct {
      std::atomic<int> next{0};
      int tasks;
      const std::function<void(int)>* task;
    } job{{0}, tasks, &task};
    team_.each([&job](int) {
      for (int k = job.next++; k < job.tasks; k = job.next++) (*job.task)(k);
    });
  }

 private:
  ThreadTeam team_;
};

// task(k) for every k < tasks: on `pool` when there is one and more than one task, else inline.
// The task reaches the pool through a one-reference wrapper: no allocation per phase.
template <class F>
void run_slabs(SlabPool* pool, int tasks, F&& task) {
  if (pool && pool->threads() > 1 && tasks > 1) {
    pool->run(tasks, [&task](int k) { task(k); });
  } else {
    for (int k = 0; k < tasks; ++k) task(k);
  }
}

// f(slab, i0, i1) for the slabs [i0, i1) of n UAVs, on `pool` (may be null).
template <class F>
void for_slabs(SlabPool* pool, int n, F&& f) {
  run_slabs(pool, slab_count(n), [&](int k) {
    const int i0 = k * kSlabUavs;
    f(k, i0, std::min(n, i0 + kSlabUavs));
  });
}

}  // namespace mfswarm
