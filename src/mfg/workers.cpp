#include "mfswarm/mfg/workers.hpp"

#include <algorithm>

namespace mfswarm {

Workers::Workers(int threads) : threads_(std::max(1, threads)) {
  for (int t = 1; t < threads_; ++t) pool_.emplace_back([this, t] { loop(t); });
}

Workers::~Workers() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& th : pool_) th.join();
}

void Workers::loop(int t) {
  long seen = 0;
  for (;;) {
    const std::function<void(int)>* job = nullptr;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
    }
    (*job)(t);
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (--pending_ == 0) done_.notify_one();
    }
  }
}

void Workers::each(const std::function<void(int)>& f) {
  if (threads_ == 1) {
    f(0);
    return;
  }
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    job_ = &f;
    pending_ = threads_ - 1;
    ++generation_;
  }
  wake_.notify_all();
  f(0);
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return pending_ == 0; });
}

void Workers::range(int count, const std::function<void(int, int, int)>& f) {
  const int n = threads_;
  each([&](int t) {
    const int begin = static_cast<int>(static_cast<long>(count) * t / n);
    const int end = static_cast<int>(static_cast<long>(count) * (t + 1) / n);
    if (begin < end) f(begin, end, t);
  });
}

}  // namespace mfswarm
