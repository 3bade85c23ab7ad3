#include "mfswarm/mfg/workers.hpp"

#include <algorithm>

namespace mfswarm {

void Workers::range(int count, const std::function<void(int, int, int)>& f) {
  // The job captures one reference, which std::function holds without allocating.
  const struct {
    long count;
    int n;
    const std::function<void(int, int, int)>* f;
  } job{count, size(), &f};
  each([&job](int t) {
    const int begin = static_cast<int>(job.count * t / job.n);
    const int end = static_cast<int>(job.count * (t + 1) / job.n);
    if (begin < end) (*job.f)(begin, end, t);
  });
}

void Workers::pieces(int count, int piece, const std::function<void(int, int, int)>& f) {
  if (size() == 1 || count <= piece) {
    f(0, count, 0);
    return;
  }
  next_.store(0);
  // As in range(), the job captures one reference.
  const struct {
    int count, piece;
    std::atomic<int>* next;
    const std::function<void(int, int, int)>* f;
  } job{count, piece, &next_, &f};
  each([&job](int t) {
    for (;;) {
      const int begin = job.next->fetch_add(job.piece);
      if (begin >= job.count) return;
      (*job.f)(begin, std::min(job.count, begin + job.piece), t);
    }
  });
}

}  // namespace mfswarm
