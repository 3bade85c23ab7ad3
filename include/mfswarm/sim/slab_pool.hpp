#pragma once
// Both cores for one replication: a small pool of threads that runs the tasks of one phase (slabs
// of UAVs) and returns when all are done. The slabs are fixed by the swarm's size, never by the
// thread count, and every reduction over slabs is combined in slab order, so a replication's data
// is bit-identical for any number of threads.
#include <algorithm>
#include <atomic>
#include <functional>
#include <memory>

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
  explicit SlabPool(int threads)
      : team_(threads),
        shares_(std::make_unique<Share[]>(static_cast<std::size_t>(team_.size()))) {}

  int threads() const { return team_.size(); }

  // Calls task(k) for k in [0, tasks), spread over the pool; the caller works too. Member t first
  // takes the slabs of its own contiguous share, [t tasks / T, (t + 1) tasks / T), in order, so
  // that every phase of a step finds its UAVs in the cache of the core that touched them last;
  // a member whose share is done then takes the next slabs of the other shares. Not reentrant.
  void run(int tasks, const std::function<void(int)>& task) {
    // The job captures one reference, which std::function holds without allocating.
    const int members = team_.size();
    Share* shares = shares_.get();
    for (int t = 0; t < members; ++t) {
      shares[t].next.store(static_cast<int>(static_cast<long>(tasks) * t / members),
                           std::memory_order_relaxed);
      shares[t].end = static_cast<int>(static_cast<long>(tasks) * (t + 1) / members);
    }
    struct {
      Share* shares;
      int members;
      const std::function<void(int)>* task;
    } job{shares, members, &task};
    team_.each([&job](int t) {
      for (int u = 0; u < job.members; ++u) {
        Share& s = job.shares[(t + u) % job.members];
        for (int k = s.next++; k < s.end; k = s.next++) (*job.task)(k);
      }
    });
  }

 private:
  struct Share {  // one member's share of a run's slabs: the next one to take, and its end
    alignas(64) std::atomic<int> next{0};
    int end = 0;
  };
  ThreadTeam team_;
  std::unique_ptr<Share[]> shares_;  // one per member, reused by every run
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
