// A condition-variable pool rather than a spinning one: the machine's cores are shared, and a
// phase's slabs take long enough (>= ~50 us) that a wake-up's few microseconds do not matter.
#include "mfswarm/sim/slab_pool.hpp"

namespace mfswarm {

SlabPool::SlabPool(int threads) {
  for (int t = 1; t < threads; ++t) helpers_.emplace_back([this] { help(); });
}

SlabPool::~SlabPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : helpers_) t.join();
}

void SlabPool::work(std::unique_lock<std::mutex>& lock) {
  while (next_ < tasks_) {
    const int k = next_++;
    ++busy_;
    lock.unlock();
    (*task_)(k);
    lock.lock();
    --busy_;
  }
  if (busy_ == 0) done_.notify_all();
}

void SlabPool::help() {
  std::unique_lock<std::mutex> lock(mutex_);
  std::uint64_t seen = generation_;
  for (;;) {
    wake_.wait(lock, [&] { return quit_ || generation_ != seen; });
    if (quit_) return;
    seen = generation_;
    work(lock);
  }
}

void SlabPool::run(int tasks, const std::function<void(int)>& task) {
  std::unique_lock<std::mutex> lock(mutex_);
  task_ = &task;
  tasks_ = tasks;
  next_ = 0;
  ++generation_;
  wake_.notify_all();
  work(lock);
  done_.wait(lock, [&] { return next_ >= tasks_ && busy_ == 0; });
  task_ = nullptr;
  tasks_ = 0;
}

}  // namespace mfswarm
